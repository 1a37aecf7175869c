//! Track layout: curvature and cant along transitions and curves, continuity,
//! reverse curves, the centreline's offset against closed forms, balance
//! speed and cant deficiency (docs/EQUATIONS.md §5), the book's curve entry (Wickens §7.6).

use railfmu::track::{CantShape, G, Layout, Section, Track, TrackError, TransitionShape, balance_cant, balance_speed};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn linear_transition_ramps_curvature_linearly_from_zero_to_one_over_r() {
    let (t, l, r) = (50.0, 20.0, 225.0);
    let track =
        Track::from_sections(&[Section::tangent(t), Section::transition(l, TransitionShape::Linear), Section::curve(100.0, r, 0.08)])
            .unwrap();
    for i in 0..=40 {
        let u = i as f64 / 40.0;
        let p = track.at(t + u * l);
        assert!(close(p.curvature, u / r, 1e-15), "u = {u}: κ = {}", p.curvature);
        assert!(close(p.cant, 0.08 * u, 1e-15), "u = {u}: cant = {}", p.cant);
        if i < 40 {
            assert!(close(p.curvature_rate, 1.0 / (r * l), 1e-15));
            assert!(close(p.cant_rate, 0.08 / l, 1e-15));
        }
    }
    // Tangent before, curve after: constant, no rates.
    let before = track.at(10.0);
    assert_eq!((before.curvature, before.curvature_rate, before.cant, before.cant_rate), (0.0, 0.0, 0.0, 0.0));
    let after = track.at(t + l + 50.0);
    assert_eq!((after.curvature, after.curvature_rate, after.cant, after.cant_rate), (1.0 / r, 0.0, 0.08, 0.0));
}

/// R̃ of the cubic parabola y = x³/(6·R̃·L) whose curvature at x = L is 1/R,
/// found here independently by fixed-point iteration on
/// R̃ = R·(1 + (L/2R̃)²)^(-3/2).
fn parabola_radius(r: f64, l: f64) -> f64 {
    let mut rt = r;
    for _ in 0..200 {
        rt = r * (1.0 + (l / (2.0 * rt)).powi(2)).powf(-1.5);
    }
    rt
}

/// Exact curvature y''/(1 + y'²)^{3/2} of y = x³/(6·R̃·L).
fn parabola_curvature(x: f64, rt: f64, l: f64) -> f64 {
    let d1 = x * x / (2.0 * rt * l);
    let d2 = x / (rt * l);
    d2 / (1.0 + d1 * d1).powf(1.5)
}

#[test]
fn cubic_parabola_transition_matches_the_closed_form_curvature() {
    let (t, l, r) = (30.0, 20.0, 225.0);
    let track = Track::from_sections(&[Section::tangent(t), Section::transition(l, TransitionShape::Cubic), Section::curve(100.0, r, 0.0)])
        .unwrap();
    let rt = parabola_radius(r, l);
    // The parabola is slightly sharper than the curve so that it ends on it:
    // (L/2R)² ≈ 0.002 gives about 0.3 %.
    assert!(rt < r && (r - rt) / r > 0.002 && (r - rt) / r < 0.004, "R̃ = {rt}");
    for i in 0..=50 {
        let x = l * i as f64 / 50.0;
        let p = track.at(t + x);
        let want = parabola_curvature(x, rt, l);
        assert!(close(p.curvature, want, 1e-14), "x = {x}: κ = {} vs closed form {want}", p.curvature);
        if i > 0 && i < 50 {
            let h = 1e-4;
            let rate = (parabola_curvature(x + h, rt, l) - parabola_curvature(x - h, rt, l)) / (2.0 * h);
            assert!(close(p.curvature_rate, rate, 1e-10), "x = {x}: κ' = {} vs {rate}", p.curvature_rate);
        }
    }
    // It meets the curve exactly.
    assert!(close(track.at(t + l).curvature, 1.0 / r, 1e-15));
    assert!(close(track.at(t + l - 1e-9).curvature, 1.0 / r, 1e-12));
    // To first order in the tangent angle it is the clothoid: κ ≈ x/(RL).
    let mid = track.at(t + l / 2.0).curvature;
    assert!(close(mid, 0.5 / r, 0.5 / r * 0.004));
}

#[test]
fn centreline_offset_matches_the_clothoid_and_cubic_parabola_closed_forms() {
    let (l, r) = (20.0, 225.0);
    // Clothoid (small angles): y = s³/(6RL) on the transition, then a circle.
    let clothoid = Track::from_sections(&[Section::transition(l, TransitionShape::Linear), Section::curve(200.0, r, 0.0)]).unwrap();
    for i in 0..=20 {
        let s = l * i as f64 / 20.0;
        let want = s.powi(3) / (6.0 * r * l);
        assert!(close(clothoid.lateral_offset(s), want, 1e-15 + want * 1e-12), "s = {s}");
        assert!(close(clothoid.heading(s), s * s / (2.0 * r * l), 1e-15));
    }
    for x in [0.0, 10.0, 57.3, 200.0, 300.0] {
        // On the circle: y = L²/(6R) + (L/2R)·x + x²/(2R) (and it continues beyond the end).
        let want = l * l / (6.0 * r) + l / (2.0 * r) * x + x * x / (2.0 * r);
        assert!(close(clothoid.lateral_offset(l + x), want, want * 1e-12), "x = {x}");
    }

    // Cubic parabola: y = s³/(6RL) to within the order (L/2R)² neglected by small angles.
    let cubic = Track::from_sections(&[Section::transition(l, TransitionShape::Cubic), Section::curve(200.0, r, 0.0)]).unwrap();
    let eps2 = (l / (2.0 * r)).powi(2);
    for i in 1..=20 {
        let s = l * i as f64 / 20.0;
        let want = s.powi(3) / (6.0 * r * l);
        let got = cubic.lateral_offset(s);
        assert!((got - want).abs() <= 2.0 * eps2 * want, "s = {s}: {got} vs {want}");
    }
    // Its heading ∫κ dx is the parabola's sin θ, with tan θ = y'(L) = L/(2R̃).
    let rt = parabola_radius(r, l);
    let theta = (l / (2.0 * rt)).atan();
    assert!(close(cubic.heading(l), theta.sin(), 1e-14), "{} vs {}", cubic.heading(l), theta.sin());
}

#[test]
fn smooth_shapes_have_zero_curvature_rate_at_their_ends() {
    for shape in [TransitionShape::Cosine, TransitionShape::Bloss] {
        let track = Track::from_sections(&[
            Section::tangent(10.0),
            Section::Transition { length: 40.0, shape, cant_shape: CantShape::Curvature },
            Section::curve(50.0, -400.0, -0.06),
        ])
        .unwrap();
        let (start, mid, end) = (track.at(10.0), track.at(30.0), track.at(50.0 - 1e-12));
        assert!(start.curvature_rate.abs() < 1e-15 && start.cant_rate.abs() < 1e-15, "{shape:?}");
        assert!(end.curvature_rate.abs() < 1e-12 && end.cant_rate.abs() < 1e-12, "{shape:?}");
        assert!(close(mid.curvature, -0.5 / 400.0, 1e-15) && close(mid.cant, -0.03, 1e-15), "{shape:?}");
        // Rate is the derivative of the value.
        let h = 1e-5;
        for s in [15.0, 22.0, 37.0, 44.0] {
            let d = (track.at(s + h).curvature - track.at(s - h).curvature) / (2.0 * h);
            assert!(close(track.at(s).curvature_rate, d, 1e-12), "{shape:?} at {s}");
            let d = (track.at(s + h).cant - track.at(s - h).cant) / (2.0 * h);
            assert!(close(track.at(s).cant_rate, d, 1e-10), "{shape:?} at {s}");
        }
    }
}

/// A layout with every kind of section, shape and a reverse curve.
fn varied_layout() -> Vec<Section> {
    vec![
        Section::tangent(30.0),
        Section::transition(25.0, TransitionShape::Linear),
        Section::curve(80.0, 300.0, 0.1),
        Section::Transition { length: 30.0, shape: TransitionShape::Cubic, cant_shape: CantShape::Curvature },
        Section::curve(60.0, -500.0, -0.05), // reverse curve, no tangent between
        Section::Transition { length: 40.0, shape: TransitionShape::Cosine, cant_shape: CantShape::Linear },
        Section::tangent(20.0),
        Section::Transition { length: 35.0, shape: TransitionShape::Bloss, cant_shape: CantShape::Bloss },
        Section::curve(70.0, 800.0, 0.03),
        Section::Transition { length: 30.0, shape: TransitionShape::Linear, cant_shape: CantShape::Cubic },
        Section::curve(40.0, 600.0, 0.04), // compound curve
        Section::transition(20.0, TransitionShape::Cubic),
        Section::tangent(50.0),
    ]
}

#[test]
fn curvature_and_cant_are_continuous_at_every_section_boundary() {
    let layout = Layout::new(&varied_layout()).unwrap();
    let starts: Vec<f64> = layout.section_starts().chain([layout.length()]).collect();
    assert_eq!(starts.len(), varied_layout().len() + 1);
    for &b in &starts {
        let h = 1e-9;
        let (lo, hi) = (layout.at(b - h), layout.at(b + h));
        assert!(close(lo.curvature, hi.curvature, 1e-12), "κ jumps at s = {b}: {} → {}", lo.curvature, hi.curvature);
        assert!(close(lo.cant, hi.cant, 1e-10), "cant jumps at s = {b}: {} → {}", lo.cant, hi.cant);
        let at = layout.at(b);
        assert!(close(at.curvature, hi.curvature, 1e-12) && close(at.cant, hi.cant, 1e-10));
    }
    // Heading and offset are continuous too (C¹ centreline).
    for &b in &starts {
        let h = 1e-7;
        let (theta, kappa) = (layout.heading(b), layout.at(b).curvature);
        assert!(close(layout.heading(b - h), layout.heading(b + h), 2.0 * h * kappa.abs() + 1e-12), "heading at {b}");
        assert!(close(layout.lateral_offset(b - h), layout.lateral_offset(b + h), 2.0 * h * theta.abs() + 1e-11), "offset at {b}");
    }
}

#[test]
fn reverse_curves_change_sign() {
    // Through a linear transition: κ crosses zero where κ0 + (κ1 − κ0)u = 0.
    let (r1, r2, l) = (300.0, -500.0, 30.0);
    let track = Track::from_sections(&[
        Section::curve(50.0, r1, 0.06),
        Section::transition(l, TransitionShape::Linear),
        Section::curve(50.0, r2, -0.04),
    ])
    .unwrap();
    assert!(track.at(25.0).curvature > 0.0 && track.at(25.0).cant > 0.0);
    assert!(track.at(100.0).curvature < 0.0 && track.at(100.0).cant < 0.0);
    let (k0, k1) = (1.0 / r1, 1.0 / r2);
    let u0 = k0 / (k0 - k1);
    assert!(close(track.at(50.0 + u0 * l).curvature, 0.0, 1e-16));
    assert!(track.at(50.0 + u0 * l - 0.01).curvature > 0.0 && track.at(50.0 + u0 * l + 0.01).curvature < 0.0);
    assert!(track.at(60.0).curvature_rate < 0.0);
    let curves = track.curves();
    assert_eq!(curves.len(), 2);
    assert!(curves[0].radius > 0.0 && curves[1].radius < 0.0);

    // With a tangent between, and abruptly without anything (allowed: the
    // curvature then jumps at the joint, as the layout says).
    let with_tangent =
        Track::from_sections(&[Section::curve(50.0, 400.0, 0.0), Section::tangent(10.0), Section::curve(50.0, -400.0, 0.0)]).unwrap();
    assert_eq!(with_tangent.at(55.0).curvature, 0.0);
    assert!(with_tangent.at(49.0).curvature > 0.0 && with_tangent.at(61.0).curvature < 0.0);
    let abrupt = Track::from_sections(&[Section::curve(50.0, 400.0, 0.0), Section::curve(50.0, -400.0, 0.0)]).unwrap();
    assert_eq!(abrupt.at(50.0 - 1e-9).curvature, 1.0 / 400.0);
    assert_eq!(abrupt.at(50.0).curvature, -1.0 / 400.0);
}

#[test]
fn before_the_start_and_beyond_the_end() {
    let entry = Track::from_sections(&[
        Section::tangent(10.0),
        Section::transition(20.0, TransitionShape::Linear),
        Section::curve(30.0, 250.0, 0.05),
    ])
    .unwrap();
    assert_eq!(entry.length(), 60.0);
    let p = entry.at(-40.0);
    assert_eq!((p.curvature, p.cant), (0.0, 0.0));
    // The last curve continues.
    for s in [60.0, 61.0, 1e4, 1e12] {
        let p = entry.at(s);
        assert_eq!((p.curvature, p.curvature_rate, p.cant, p.cant_rate), (1.0 / 250.0, 0.0, 0.05, 0.0), "s = {s}");
    }
    // A layout starting on a curve: the curve extends backwards.
    let on_curve = Track::from_sections(&[
        Section::curve(100.0, -350.0, -0.02),
        Section::transition(20.0, TransitionShape::Linear),
        Section::tangent(5.0),
    ])
    .unwrap();
    assert_eq!(on_curve.at(-10.0).curvature, -1.0 / 350.0);
    assert_eq!(on_curve.at(-10.0).cant, -0.02);
    assert!(close(on_curve.lateral_offset(-10.0), -100.0 / (2.0 * 350.0), 1e-15));
    assert_eq!(on_curve.at(500.0).curvature, 0.0);
    // No sections: straight and level everywhere.
    let straight = Track::straight();
    assert_eq!(straight.at(123.0), Default::default());
    assert_eq!(straight.curves().len(), 0);
}

#[test]
fn balance_speed_and_cant_deficiency_follow_theory_section_5() {
    // docs/EQUATIONS.md §5: cant deficiency acceleration V²/R0 − g·φ0, g = 9.81.
    assert_eq!(G, 9.81);
    let track = Track::from_sections(&[
        Section::tangent(10.0),
        Section::transition(20.0, TransitionShape::Linear),
        Section::curve(100.0, 225.0, 0.1),
        Section::transition(20.0, TransitionShape::Linear),
        Section::curve(100.0, -300.0, -0.05),
        Section::transition(20.0, TransitionShape::Linear),
        Section::curve(50.0, 1000.0, 0.0),
        Section::transition(20.0, TransitionShape::Linear),
        Section::curve(50.0, 800.0, -0.01),
    ])
    .unwrap();
    let curves = track.curves();
    assert_eq!(curves.len(), 4);
    let c = curves[0];
    assert_eq!((c.index, c.start, c.end, c.radius, c.cant), (3, 30.0, 130.0, 225.0, 0.1));
    assert!(close(c.balance_speed.unwrap(), (9.81_f64 * 0.1 * 225.0).sqrt(), 1e-12));
    assert!(close(c.cant_deficiency(20.0), 400.0 / 225.0 - 9.81 * 0.1, 1e-12));
    assert!(close(c.cant_deficiency(c.balance_speed.unwrap()), 0.0, 1e-12));
    assert!(c.cant_deficiency(10.0) < 0.0, "below balance speed: cant excess");
    // A right-hand curve: the same figures, positive for deficiency.
    let c = curves[1];
    assert!(close(c.balance_speed.unwrap(), (9.81_f64 * 0.05 * 300.0).sqrt(), 1e-12));
    assert!(close(c.cant_deficiency(25.0), 625.0 / 300.0 - 9.81 * 0.05, 1e-12));
    assert!(close(c.lateral_acceleration(25.0), -(625.0 / 300.0 - 9.81 * 0.05), 1e-12));
    // No cant: balanced only at rest. Adverse cant: never.
    assert_eq!(curves[2].balance_speed, Some(0.0));
    assert_eq!(curves[3].balance_speed, None);
    assert!(close(curves[3].cant_deficiency(30.0), 900.0 / 800.0 + 9.81 * 0.01, 1e-12));
    let all = track.cant_deficiency(20.0);
    assert_eq!(all.len(), 4);
    assert!(close(all[2], 400.0 / 1000.0, 1e-12));
    // Pointwise, along the first curve.
    assert!(close(track.lateral_acceleration_at(80.0, 20.0), 400.0 / 225.0 - 9.81 * 0.1, 1e-12));
    // The free functions.
    assert!(close(balance_speed(225.0, 0.1).unwrap(), (9.81_f64 * 22.5).sqrt(), 1e-12));
    assert_eq!(balance_speed(225.0, -0.1), None);
    assert_eq!(balance_speed(0.0, 0.1), None);
}

#[test]
fn the_books_curve_entry_has_zero_cant_deficiency_throughout() {
    // Wickens §7.6: R0 = 225 m via a 20 m cubic parabolic transition at
    // 15 m/s, canted for zero cant deficiency: φ0 = V²/(gR) = 0.1019 rad.
    let cant = balance_cant(15.0, 225.0);
    assert!(close(cant, 225.0 / (9.81 * 225.0), 1e-15));
    assert!(close(cant, 0.1019, 5e-5), "{cant}");
    assert!(close(balance_cant(15.0, -225.0), -cant, 1e-15));
    let track = Track::curve_entry(40.0, 20.0, 225.0, cant, TransitionShape::Cubic).unwrap();
    assert_eq!(track.layout().sections().len(), 3);
    let c = track.curves()[0];
    assert_eq!((c.start, c.radius), (60.0, 225.0));
    assert!(close(c.balance_speed.unwrap(), 15.0, 1e-12));
    for i in 0..=200 {
        let s = i as f64 * 0.5;
        assert!(close(track.lateral_acceleration_at(s, 15.0), 0.0, 1e-14), "s = {s}");
    }
    assert!(close(track.cant_deficiency(15.0)[0], 0.0, 1e-14));
    assert!(close(track.at(50.0).curvature, 0.5 / 225.0, 0.5 / 225.0 * 0.004));
    // Without a tangent the transition starts at s = 0.
    let t0 = Track::curve_entry(0.0, 20.0, 225.0, cant, TransitionShape::Linear).unwrap();
    assert_eq!(t0.layout().sections().len(), 2);
    assert!(close(t0.at(10.0).curvature, 0.5 / 225.0, 1e-15));
}

fn section_error(sections: &[Section]) -> (usize, &'static str, String) {
    match Layout::new(sections) {
        Err(TrackError::Section { index, field, value, allowed, .. }) => {
            let e = Layout::new(sections).unwrap_err().to_string();
            assert!(e.contains(field) && e.contains(&value) && e.contains(&allowed), "{e}");
            (index, field, value)
        }
        other => panic!("expected a section error, got {other:?}"),
    }
}

#[test]
fn invalid_layouts_are_refused_with_the_section_field_and_value() {
    let (i, f, v) = section_error(&[Section::tangent(10.0), Section::tangent(-5.0)]);
    assert_eq!((i, f, v.as_str()), (2, "length", "-5"));
    let (i, f, _) = section_error(&[Section::curve(10.0, 0.0, 0.0)]);
    assert_eq!((i, f), (1, "radius"));
    let (i, f, _) = section_error(&[Section::curve(10.0, f64::INFINITY, 0.0)]);
    assert_eq!((i, f), (1, "radius"));
    let (i, f, v) = section_error(&[Section::curve(10.0, 300.0, 150.0)]);
    assert_eq!((i, f, v.as_str()), (1, "cant", "150"));
    let (i, f, _) = section_error(&[Section::transition(f64::NAN, TransitionShape::Linear), Section::tangent(1.0)]);
    assert_eq!((i, f), (1, "length"));
    // A cubic parabola cannot turn through much: 10 m into a 10 m radius.
    let (i, f, _) = section_error(&[Section::transition(10.0, TransitionShape::Cubic), Section::curve(10.0, 10.0, 0.0)]);
    assert_eq!((i, f), (1, "shape"));
    // ... but a clothoid can.
    assert!(Layout::new(&[Section::transition(10.0, TransitionShape::Linear), Section::curve(10.0, 10.0, 0.0)]).is_ok());

    match Layout::new(&[Section::tangent(10.0), Section::transition(20.0, TransitionShape::Linear)]) {
        Err(e @ TrackError::Transition { index: 2, .. }) => assert!(e.to_string().contains("last section"), "{e}"),
        other => panic!("{other:?}"),
    }
    match Layout::new(&[
        Section::transition(20.0, TransitionShape::Linear),
        Section::transition(20.0, TransitionShape::Linear),
        Section::curve(10.0, 100.0, 0.0),
    ]) {
        Err(e @ TrackError::Transition { index: 1, .. }) => assert!(e.to_string().contains("another transition"), "{e}"),
        other => panic!("{other:?}"),
    }
}
