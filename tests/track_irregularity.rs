//! Lateral alignment: the seeded generator, synthesis from the FRA and ERRI
//! spectra (variance against an independent integral of the published
//! densities, spectral shape, zero mean, reproducibility), interpolation of
//! measured samples and the fade-in.

use std::f64::consts::TAU;

use railfmu::track::irregularity::SplitMix64;
use railfmu::track::{
    Alignment, GeneratedAlignment, Interpolation, Irregularity, Layout, MeasuredAlignment, Spectrum, SpectrumName, SynthesisOptions, Track,
};

/// The published densities, typed in here from the sources independently of
/// the library (m²/(rad/m), Ω in rad/m): FRA alignment
/// k·A·Ωc²/(Ω²(Ω²+Ωc²)), k = 0.25, A in cm²·rad/m; ERRI B176
/// A·Ωc²/((Ω²+Ωr²)(Ω²+Ωc²)).
fn published_psd(name: SpectrumName, w: f64) -> f64 {
    let fra = |a_cm2: f64| 0.25 * a_cm2 * 1e-4 * 0.8245_f64.powi(2) / (w * w * (w * w + 0.8245_f64.powi(2)));
    let erri = |a: f64| a * 0.8246_f64.powi(2) / ((w * w + 0.0206_f64.powi(2)) * (w * w + 0.8246_f64.powi(2)));
    match name {
        SpectrumName::FraClass1 => fra(3.3634),
        SpectrumName::FraClass2 => fra(1.2107),
        SpectrumName::FraClass3 => fra(0.4128),
        SpectrumName::FraClass4 => fra(0.3027),
        SpectrumName::FraClass5 => fra(0.0762),
        SpectrumName::FraClass6 => fra(0.0339),
        SpectrumName::ErriLow => erri(2.119e-7),
        SpectrumName::ErriHigh => erri(6.125e-7),
    }
}

/// ∫ f over [a, b] by composite Simpson in ln Ω (the densities span decades).
fn simpson_log(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let (la, lb) = (a.ln(), b.ln());
    let h = (lb - la) / n as f64;
    let g = |x: f64| {
        let w = x.exp();
        f(w) * w
    };
    let mut sum = g(la) + g(lb);
    for i in 1..n {
        sum += g(la + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    sum * h / 3.0
}

/// Mean and variance of `f` sampled on a uniform grid over [0, length).
fn sample_stats(f: impl Fn(f64) -> f64, length: f64, n: usize) -> (f64, f64) {
    let h = length / n as f64;
    let xs: Vec<f64> = (0..n).map(|i| f((i as f64 + 0.37) * h)).collect();
    let mean = xs.iter().sum::<f64>() / n as f64;
    let var = xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n as f64;
    (mean, var)
}

#[test]
fn splitmix64_reproduces_the_reference_sequence() {
    // First outputs of Vigna's splitmix64.c for seed 1234567.
    let mut g = SplitMix64::new(1_234_567);
    let want = [6457827717110365317u64, 3203168211198807973, 9817491932198370423, 4593380528125082431, 16408922859458223821];
    for w in want {
        assert_eq!(g.next_u64(), w);
    }
    let mut g = SplitMix64::new(7);
    let mut sum = 0.0;
    for _ in 0..100_000 {
        let u = g.next_f64();
        assert!((0.0..1.0).contains(&u));
        sum += u;
    }
    assert!((sum / 100_000.0 - 0.5).abs() < 0.005);
}

#[test]
fn the_library_densities_are_the_published_ones() {
    for name in SpectrumName::ALL {
        let s = name.spectrum();
        for w in [0.01, 0.0898, 0.3, 0.8246, 2.0, 5.0] {
            let (got, want) = (s.psd(w), published_psd(name, w));
            assert!((got - want).abs() <= want * 1e-12, "{name:?} at {w}: {got} vs {want}");
        }
    }
    assert!(Spectrum::fra_class(0).is_none() && Spectrum::fra_class(7).is_none());
    assert!(Spectrum::new(1e-7, 0.5, 0.8).is_none() && Spectrum::new(-1.0, 0.8, 0.0).is_none());
}

#[test]
fn closed_form_band_variance_agrees_with_quadrature() {
    for name in SpectrumName::ALL {
        let want = simpson_log(|w| published_psd(name, w), TAU / 70.0, TAU / 3.0, 4000);
        let got = name.spectrum().band_variance(3.0, 70.0);
        assert!((got - want).abs() <= want * 1e-9, "{name:?}: {got} vs {want}");
    }
}

#[test]
fn generated_variance_matches_the_psd_integral_over_the_band_and_the_mean_is_zero() {
    let options = SynthesisOptions::default(); // 3–70 m, period 2000 m
    for name in SpectrumName::ALL {
        let g = GeneratedAlignment::new(&name.spectrum(), 42, &options).unwrap();
        let integral = simpson_log(|w| published_psd(name, w), TAU / 70.0, TAU / 3.0, 4000);
        // Sampled through the interpolating evaluation, off the grid points.
        let (mean, var) = sample_stats(|s| g.eval(s).0, g.period(), 80_000);
        let sigma = integral.sqrt();
        assert!((var - integral).abs() <= 0.02 * integral, "{name:?}: variance {var:e} vs ∫S = {integral:e}");
        assert!(mean.abs() <= 1e-3 * sigma, "{name:?}: mean {mean:e}, σ {sigma:e}");
        assert!((g.variance() - integral).abs() <= 1e-6 * integral);
        // A 500 m window of one realisation is a sample: its variance scatters, but not wildly.
        let (_, window) = sample_stats(|s| g.eval(300.0 + s).0, 500.0, 10_000);
        assert!(window > 0.3 * integral && window < 2.0 * integral, "{name:?}: window variance {window:e}");
    }
    // Magnitudes one expects: ERRI low about 1.4 mm r.m.s., FRA class 5 about 4 mm.
    let rms = |n: SpectrumName| n.spectrum().band_variance(3.0, 70.0).sqrt();
    assert!((rms(SpectrumName::ErriLow) - 1.39e-3).abs() < 0.05e-3, "{}", rms(SpectrumName::ErriLow));
    assert!((rms(SpectrumName::FraClass5) - 4.22e-3).abs() < 0.1e-3, "{}", rms(SpectrumName::FraClass5));
    assert!(rms(SpectrumName::FraClass1) > rms(SpectrumName::FraClass6));
}

#[test]
fn a_settable_band_gives_the_variance_of_that_band() {
    let options = SynthesisOptions { wavelength_min: 5.0, wavelength_max: 40.0, period: 1000.0, step: Some(0.2) };
    let g = GeneratedAlignment::new(&Spectrum::erri_high(), 3, &options).unwrap();
    let integral = simpson_log(|w| published_psd(SpectrumName::ErriHigh, w), TAU / 40.0, TAU / 5.0, 4000);
    let (_, var) = sample_stats(|s| g.eval(s).0, 1000.0, 40_000);
    assert!((var - integral).abs() <= 0.02 * integral, "{var:e} vs {integral:e}");
    for c in g.components() {
        assert!(c.wavenumber > TAU / 40.0 - TAU / 1000.0 && c.wavenumber < TAU / 5.0 + TAU / 1000.0);
    }
}

#[test]
fn generated_signal_has_the_spectrums_shape() {
    // Fourier coefficients of the sampled signal at individual harmonics
    // against sqrt(2·S(Ω)·ΔΩ) of the published density.
    let period = 1000.0;
    let options = SynthesisOptions { period, ..SynthesisOptions::default() };
    for name in [SpectrumName::FraClass4, SpectrumName::ErriLow] {
        let g = GeneratedAlignment::new(&name.spectrum(), 9, &options).unwrap();
        let n = 20_000;
        let h = period / n as f64;
        let ys: Vec<f64> = (0..n).map(|i| g.eval(i as f64 * h).0).collect();
        for k in [16usize, 40, 100, 200, 320] {
            let w = k as f64 * TAU / period;
            let (mut re, mut im) = (0.0, 0.0);
            for (i, y) in ys.iter().enumerate() {
                let (sn, cs) = (w * i as f64 * h).sin_cos();
                re += y * cs;
                im -= y * sn;
            }
            let amplitude = 2.0 * (re * re + im * im).sqrt() / n as f64;
            let want = (2.0 * published_psd(name, w) * TAU / period).sqrt();
            assert!((amplitude - want).abs() <= 0.01 * want, "{name:?} k = {k}: {amplitude:e} vs {want:e}");
        }
        // No power outside the band (λ > 70 m).
        let w = 5.0 * TAU / period;
        let (mut re, mut im) = (0.0, 0.0);
        for (i, y) in ys.iter().enumerate() {
            let (sn, cs) = (w * i as f64 * h).sin_cos();
            re += y * cs;
            im -= y * sn;
        }
        assert!(2.0 * (re * re + im * im).sqrt() / (n as f64) < 1e-9);
    }
}

#[test]
fn the_same_seed_gives_the_same_signal_and_another_seed_another() {
    let spectrum = SpectrumName::FraClass5.spectrum();
    let options = SynthesisOptions::default();
    let a = GeneratedAlignment::new(&spectrum, 1, &options).unwrap();
    let b = GeneratedAlignment::new(&spectrum, 1, &options).unwrap();
    let c = GeneratedAlignment::new(&spectrum, 2, &options).unwrap();
    assert_eq!(a, b);
    let mut differ = 0;
    for i in 0..1000 {
        let s = i as f64 * 1.37 - 100.0;
        assert_eq!(a.eval(s).0.to_bits(), b.eval(s).0.to_bits());
        assert_eq!(a.eval(s).1.to_bits(), b.eval(s).1.to_bits());
        if (a.eval(s).0 - c.eval(s).0).abs() > 1e-4 {
            differ += 1;
        }
    }
    assert!(differ > 500, "seeds 1 and 2 give nearly the same signal ({differ} of 1000 points differ)");
    // The phases are the generator's, in order of frequency.
    let mut rng = SplitMix64::new(1);
    for comp in a.components().iter().take(20) {
        assert_eq!(comp.phase, TAU * rng.next_f64());
    }
}

#[test]
fn interpolation_follows_the_exact_sum_and_the_slope_is_its_derivative() {
    let g = GeneratedAlignment::new(&Spectrum::erri_high(), 11, &SynthesisOptions::default()).unwrap();
    let sigma = g.variance().sqrt();
    let slope_sigma = g.components().iter().map(|c| (c.amplitude * c.wavenumber).powi(2) / 2.0).sum::<f64>().sqrt();
    let mut rng = SplitMix64::new(5);
    for _ in 0..500 {
        let s = -3000.0 + 9000.0 * rng.next_f64();
        let (y, dy) = g.eval(s);
        let (ye, dye) = g.exact(s);
        assert!((y - ye).abs() < 1e-4 * sigma, "s = {s}: {y:e} vs {ye:e}");
        assert!((dy - dye).abs() < 1e-3 * slope_sigma, "s = {s}: slope {dy:e} vs {dye:e}");
    }
    // Periodic with its period, continuous at the wrap.
    let p = g.period();
    for s in [0.0, 17.3, 1234.5] {
        assert!((g.eval(s).0 - g.eval(s + p).0).abs() < 1e-12 * sigma.max(1.0));
    }
    let (lo, hi) = (g.eval(p - 1e-9), g.eval(p + 1e-9));
    assert!((lo.0 - hi.0).abs() < 1e-10 && (lo.1 - hi.1).abs() < 1e-6);
}

#[test]
fn synthesis_options_are_checked() {
    let s = Spectrum::erri_low();
    let with = |f: fn(&mut SynthesisOptions)| {
        let mut o = SynthesisOptions::default();
        f(&mut o);
        GeneratedAlignment::new(&s, 1, &o).unwrap_err().to_string()
    };
    assert!(with(|o| o.wavelength_min = -1.0).contains("wavelength_min"));
    assert!(with(|o| o.wavelength_max = 2.0).contains("wavelength_max"));
    assert!(with(|o| o.period = 100.0).contains("length"));
    assert!(with(|o| o.step = Some(1.0)).contains("step"));
    assert!(with(|o| o.step = Some(1e-9)).contains("step"));
}

#[test]
fn measured_samples_interpolate_linearly_or_by_a_natural_spline() {
    let pts = [(0.0, 0.0), (2.0, 0.004), (5.0, -0.002), (6.0, 0.001), (10.0, 0.0)];
    let lin = MeasuredAlignment::new(&pts, Interpolation::Linear).unwrap();
    assert_eq!(lin.eval(1.0), (0.002, 0.002));
    let (y, dy) = lin.eval(3.5);
    assert!((y - 0.001).abs() < 1e-15 && (dy + 0.002).abs() < 1e-15);
    // Outside: the end values, no slope.
    assert_eq!(lin.eval(-5.0), (0.0, 0.0));
    assert_eq!(lin.eval(50.0), (0.0, 0.0));

    let cub = MeasuredAlignment::new(&pts, Interpolation::Cubic).unwrap();
    for &(s, y) in &pts {
        assert!((cub.eval(s).0 - y).abs() < 1e-15, "through the sample at {s}");
    }
    // Slope continuous across samples, and the derivative of the value.
    for &(s, _) in &pts[1..4] {
        let (l, r) = (cub.eval(s - 1e-9).1, cub.eval(s + 1e-9).1);
        assert!((l - r).abs() < 1e-9, "slope jumps at {s}: {l} vs {r}");
    }
    for s in [0.5, 2.7, 4.9, 5.5, 8.0] {
        let d = (cub.eval(s + 1e-6).0 - cub.eval(s - 1e-6).0) / 2e-6;
        assert!((cub.eval(s).1 - d).abs() < 1e-8, "at {s}");
    }
    // A spline through samples of a smooth curve is close to it.
    let wave: Vec<(f64, f64)> = (0..=200).map(|i| (i as f64 * 0.5, 0.003 * (i as f64 * 0.5 * TAU / 20.0).sin())).collect();
    let spline = MeasuredAlignment::new(&wave, Interpolation::Cubic).unwrap();
    for s in [10.1, 33.3, 71.7] {
        assert!((spline.eval(s).0 - 0.003 * (s * TAU / 20.0).sin()).abs() < 1e-7);
    }
    assert!(MeasuredAlignment::new(&[(0.0, 0.0)], Interpolation::Linear).is_err());
    assert!(MeasuredAlignment::new(&[(0.0, 0.0), (0.0, 1.0)], Interpolation::Linear).unwrap_err().contains("sample 2"));
}

#[test]
fn scale_offset_start_and_fade_in() {
    let m = MeasuredAlignment::new(&[(0.0, 0.001), (1000.0, 0.001)], Interpolation::Linear).unwrap();
    let irr = Irregularity::new(Alignment::Measured(m)).with_scale(2.0).with_offset(10.0).with_start(100.0, 20.0);
    assert_eq!(irr.eval(50.0), (0.0, 0.0));
    assert_eq!(irr.eval(99.999), (0.0, 0.0));
    let (y, dy) = irr.eval(110.0);
    assert!((y - 0.001).abs() < 1e-15, "half-way through the fade: {y}");
    assert!((dy - 0.002 * std::f64::consts::PI / 40.0).abs() < 1e-15);
    assert!((irr.eval(120.0).0 - 0.002).abs() < 1e-15 && irr.eval(120.0).1 == 0.0);
    // Continuous at both ends of the fade.
    assert!(irr.eval(100.0 + 1e-9).0.abs() < 1e-15);
    assert!((irr.eval(120.0 - 1e-9).0 - 0.002).abs() < 1e-12);
    // The offset shifts the samples: the file's s = 0 is at track s = 10.
    let m = MeasuredAlignment::new(&[(0.0, 0.0), (10.0, 0.01)], Interpolation::Linear).unwrap();
    let shifted = Irregularity::new(Alignment::Measured(m)).with_offset(10.0);
    assert!((shifted.eval(15.0).0 - 0.005).abs() < 1e-15);
    // On a track.
    let track = Track::new(Layout::straight(), shifted);
    assert!((track.at(15.0).y0 - 0.005).abs() < 1e-15 && (track.at(15.0).y0_slope - 0.001).abs() < 1e-15);
    assert_eq!(Track::straight().at(15.0).y0, 0.0);
}
