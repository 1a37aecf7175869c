//! Property tests: for any valid layout and irregularity, `Track::at(s)` is
//! finite for every finite s and never panics; curvature and cant stay within
//! the layout's extremes (no shape overshoots).

use std::sync::OnceLock;

use proptest::prelude::*;
use railfmu::track::{
    Alignment, CantShape, GeneratedAlignment, Interpolation, Irregularity, Layout, MeasuredAlignment, Section, Spectrum, SynthesisOptions,
    Track, TransitionShape,
};

fn shape() -> impl Strategy<Value = TransitionShape> {
    prop_oneof![Just(TransitionShape::Linear), Just(TransitionShape::Cubic), Just(TransitionShape::Cosine), Just(TransitionShape::Bloss)]
}

fn cant_shape() -> impl Strategy<Value = CantShape> {
    prop_oneof![
        Just(CantShape::Linear),
        Just(CantShape::Cubic),
        Just(CantShape::Cosine),
        Just(CantShape::Bloss),
        Just(CantShape::Curvature)
    ]
}

fn section() -> impl Strategy<Value = Section> {
    let length = 0.01f64..2000.0;
    prop_oneof![
        length.clone().prop_map(Section::tangent),
        (length.clone(), shape(), cant_shape()).prop_map(|(length, shape, cant_shape)| Section::Transition { length, shape, cant_shape }),
        (length, 5.0f64..1e5, any::<bool>(), -0.2f64..0.2).prop_map(|(length, r, left, cant)| Section::curve(
            length,
            if left { r } else { -r },
            cant
        )),
    ]
}

/// Any list of sections made valid: a tangent after a transition that would
/// otherwise be last or followed by another; cubic parabolas too steep to
/// exist replaced by clothoids.
fn layout() -> impl Strategy<Value = Vec<Section>> {
    prop::collection::vec(section(), 0..12).prop_map(|raw| {
        let mut out: Vec<Section> = Vec::new();
        for (i, s) in raw.iter().enumerate() {
            out.push(*s);
            let next_ok = matches!(raw.get(i + 1), Some(Section::Tangent { .. } | Section::Curve { .. }));
            if matches!(s, Section::Transition { .. }) && !next_ok {
                out.push(Section::tangent(10.0));
            }
        }
        if Layout::new(&out).is_err() {
            for s in &mut out {
                if let Section::Transition { shape, cant_shape, .. } = s {
                    *shape = TransitionShape::Linear;
                    if *cant_shape == CantShape::Cubic {
                        *cant_shape = CantShape::Linear;
                    }
                }
            }
        }
        out
    })
}

fn generated() -> &'static GeneratedAlignment {
    static G: OnceLock<GeneratedAlignment> = OnceLock::new();
    G.get_or_init(|| {
        let o = SynthesisOptions { period: 500.0, step: Some(0.25), ..SynthesisOptions::default() };
        GeneratedAlignment::new(&Spectrum::fra_class(3).unwrap(), 17, &o).unwrap()
    })
}

fn irregularity() -> impl Strategy<Value = Irregularity> {
    let measured = prop::collection::vec((0.01f64..50.0, -0.01f64..0.01), 2..30).prop_map(|steps| {
        let mut s = -100.0;
        let pts: Vec<(f64, f64)> = steps
            .iter()
            .map(|&(ds, y)| {
                s += ds;
                (s, y)
            })
            .collect();
        pts
    });
    prop_oneof![
        Just(Irregularity::none()),
        (measured, any::<bool>()).prop_map(|(pts, cubic)| {
            let interp = if cubic { Interpolation::Cubic } else { Interpolation::Linear };
            Irregularity::new(Alignment::Measured(MeasuredAlignment::new(&pts, interp).unwrap()))
        }),
        (-1e3f64..1e3, 0.0f64..100.0, 0.0f64..3.0).prop_map(|(start, fade, scale)| {
            Irregularity::new(Alignment::Generated(generated().clone())).with_start(start, fade).with_scale(scale)
        }),
    ]
}

fn any_finite() -> impl Strategy<Value = f64> {
    prop_oneof![-1e4f64..1e4, prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO, Just(f64::MAX), Just(f64::MIN),]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn at_is_finite_for_any_finite_distance(sections in layout(), irr in irregularity(), ss in prop::collection::vec(any_finite(), 1..40)) {
        let layout = Layout::new(&sections).expect("the strategy gives valid layouts");
        let (kmax, cmax) = sections.iter().fold((0.0f64, 0.0f64), |(k, c), s| match *s {
            Section::Curve { radius, cant, .. } => (k.max(1.0 / radius.abs()), c.max(cant.abs())),
            _ => (k, c),
        });
        let track = Track::new(layout, irr);
        // Also every section boundary, exactly and just either side.
        let mut points = ss.clone();
        for b in track.layout().section_starts().chain([track.length()]) {
            points.extend([b, b - 1e-9, b + 1e-9]);
        }
        for s in points {
            let p = track.at(s);
            for (name, v) in [("curvature", p.curvature), ("curvature_rate", p.curvature_rate), ("cant", p.cant),
                              ("cant_rate", p.cant_rate), ("y0", p.y0), ("y0_slope", p.y0_slope)] {
                prop_assert!(v.is_finite(), "{name} = {v} at s = {s}");
            }
            prop_assert!(p.curvature.abs() <= kmax * (1.0 + 1e-12), "κ = {} beyond the layout's {kmax} at s = {s}", p.curvature);
            prop_assert!(p.cant.abs() <= cmax * (1.0 + 1e-12) + 1e-300, "cant = {} beyond {cmax} at s = {s}", p.cant);
            if s.abs() < 1e6 {
                prop_assert!(track.lateral_offset(s).is_finite() && track.heading(s).is_finite());
            }
        }
        // Non-finite distances do not panic either.
        for s in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let _ = track.at(s);
        }
    }

    #[test]
    fn curves_report_consistent_figures(sections in layout(), speed in 0.0f64..120.0) {
        let track = Track::new(Layout::new(&sections).unwrap(), Irregularity::none());
        for c in track.curves() {
            prop_assert!(c.end > c.start);
            let p = track.at(0.5 * (c.start + c.end));
            prop_assert_eq!(p.curvature, 1.0 / c.radius);
            prop_assert_eq!(p.cant, c.cant);
            if let Some(v) = c.balance_speed {
                prop_assert!(c.cant_deficiency(v).abs() <= 1e-9 * (1.0 + v * v * c.curvature().abs()));
            }
            let d = c.cant_deficiency(speed);
            prop_assert!((d - (speed * speed / c.radius.abs() - 9.81 * c.cant * c.radius.signum())).abs() <= 1e-9 * (1.0 + d.abs()));
        }
    }
}
