//! Scalar root finding and minimisation (Brent 1973, *Algorithms for
//! Minimization without Derivatives*, ch. 4 and 5), allocation free, and a
//! fast cube root for the Hertz loads of the right-hand side.

/// The cube root of `x`, for the Hertz loads evaluated at every right-hand
/// side: within two units in the last place of [`f64::cbrt`] (which is
/// correctly rounded and several times slower here) for positive normal
/// numbers between 1e-300 and 1e300, and [`f64::cbrt`] itself elsewhere.
/// The first guess divides the exponent by three in the bit pattern (with
/// Kahan's offset: within 3.2 %), then two Halley steps
/// `y·(y³ + 2x)/(2y³ + x)` (each cubes the error: 3e-5, 1e-14) and one
/// Newton step to the last digits.
#[inline]
pub fn cbrt(x: f64) -> f64 {
    if !(x > 1e-300 && x < 1e300) {
        return x.cbrt();
    }
    let mut y = f64::from_bits(x.to_bits() / 3 + 0x2a9f_7893_0000_0000);
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * x) / (2.0 * y3 + x);
    }
    y - (y * y * y - x) / (3.0 * y * y)
}

/// Minimises `f` on `[a, b]` to absolute tolerance `tol` in x by golden
/// sections with parabolic steps. Returns `(x, f(x))`; never leaves `[a, b]`,
/// so a minimum on an end of the interval is found there.
pub fn minimize<F: FnMut(f64) -> f64>(mut f: F, a: f64, b: f64, tol: f64) -> (f64, f64) {
    const CGOLD: f64 = 0.381_966_011_250_105_1;
    let (mut a, mut b) = if a <= b { (a, b) } else { (b, a) };
    let mut x = a + CGOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = f(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0_f64, 0.0_f64);
    for _ in 0..200 {
        let xm = 0.5 * (a + b);
        let tol1 = tol + 1e-12 * x.abs();
        let tol2 = 2.0 * tol1;
        if (x - xm).abs() <= tol2 - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol1 {
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < tol2 || b - u < tol2 {
                    d = if xm >= x { tol1 } else { -tol1 };
                }
                golden = false;
            }
        }
        if golden {
            e = if x >= xm { a - x } else { b - x };
            d = CGOLD * e;
        }
        let u = if d.abs() >= tol1 { x + d } else { x + tol1.copysign(d) };
        let u = u.clamp(a, b);
        let fu = f(u);
        if fu <= fx {
            if u >= x {
                a = x
            } else {
                b = x
            }
            v = w;
            fv = fw;
            w = x;
            fw = fx;
            x = u;
            fx = fu;
        } else {
            if u < x {
                a = u
            } else {
                b = u
            }
            if fu <= fw || w == x {
                v = w;
                fv = fw;
                w = u;
                fw = fu;
            } else if fu <= fv || v == x || v == w {
                v = u;
                fv = fu;
            }
        }
    }
    // Golden sections never evaluate the interval ends; check them.
    let (fa, fb) = (f(a), f(b));
    if fa < fx && fa <= fb {
        (a, fa)
    } else if fb < fx {
        (b, fb)
    } else {
        (x, fx)
    }
}

/// Finds a root of `f` in `[a, b]` where `f(a)` and `f(b)` have opposite
/// signs (Brent's method), to absolute tolerance `tol`. Returns `None` if the
/// signs do not differ or an evaluation is not finite.
pub fn root<F: FnMut(f64) -> f64>(mut f: F, a: f64, b: f64, fa: f64, fb: f64, tol: f64) -> Option<f64> {
    let (mut a, mut b, mut fa, mut fb) = (a, b, fa, fb);
    if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 {
        return None;
    }
    if fa == 0.0 {
        return Some(a);
    }
    if fb == 0.0 {
        return Some(b);
    }
    let (mut c, mut fc) = (a, fa);
    let (mut d, mut e) = (b - a, b - a);
    for _ in 0..200 {
        if fb * fc > 0.0 {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let tol1 = 2.0 * f64::EPSILON * b.abs() + 0.5 * tol;
        let xm = 0.5 * (c - b);
        if xm.abs() <= tol1 || fb == 0.0 {
            return Some(b);
        }
        if e.abs() >= tol1 && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q);
            if a == c {
                p = 2.0 * xm * s;
                q = 1.0 - s;
            } else {
                let qq = fa / fc;
                let r = fb / fc;
                p = s * (2.0 * xm * qq * (qq - r) - (b - a) * (r - 1.0));
                q = (qq - 1.0) * (r - 1.0) * (s - 1.0);
            }
            if p > 0.0 {
                q = -q;
            }
            p = p.abs();
            let min1 = 3.0 * xm * q - (tol1 * q).abs();
            let min2 = (e * q).abs();
            if 2.0 * p < min1.min(min2) {
                e = d;
                d = p / q;
            } else {
                d = xm;
                e = d;
            }
        } else {
            d = xm;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > tol1 { d } else { tol1.copysign(xm) };
        fb = f(b);
        if !fb.is_finite() {
            return None;
        }
    }
    Some(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Within two ulp of the correctly rounded `f64::cbrt` over the range
    /// it is used in and far beyond, exact for cubes of small integers, and
    /// the library function's answer outside the range.
    #[test]
    fn fast_cube_root_agrees_with_the_library() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut worst = 0.0_f64;
        for _ in 0..200_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            let x = 10f64.powf(u * 560.0 - 280.0);
            let (a, b) = (cbrt(x), x.cbrt());
            worst = worst.max(((a - b) / b).abs() / f64::EPSILON);
        }
        assert!(worst <= 2.0, "{worst} ulp");
        for k in 1..200 {
            let k = k as f64;
            assert_eq!(cbrt(k * k * k), k);
        }
        for x in [0.0, -8.0, 1e-310, 1e305, f64::INFINITY, f64::NAN] {
            let (a, b) = (cbrt(x), x.cbrt());
            assert!(a == b || (a.is_nan() && b.is_nan()), "{x}");
        }
    }

    #[test]
    fn minimum_of_a_parabola_and_at_an_end() {
        let (x, fx) = minimize(|x| (x - 0.3).powi(2) + 1.0, -1.0, 2.0, 1e-12);
        assert!((x - 0.3).abs() < 1e-8 && (fx - 1.0).abs() < 1e-15);
        let (x, _) = minimize(|x| x, 0.5, 2.0, 1e-12);
        assert_eq!(x, 0.5);
    }

    #[test]
    fn root_of_a_cubic() {
        let f = |x: f64| x * x * x - 2.0;
        let r = root(f, 0.0, 3.0, f(0.0), f(3.0), 1e-14).unwrap();
        assert!((r - 2f64.cbrt()).abs() < 1e-13);
        assert!(root(f, 2.0, 3.0, f(2.0), f(3.0), 1e-14).is_none());
    }
}
