//! Placing wheel and rail profiles in track axes: gauge, rail inclination,
//! wheel spacing and nominal radius.
//!
//! Track axes: `y` lateral, positive to the left; `z` down; origin on the
//! track centre line at the height of the rail tops. The left wheel and
//! rail are at `+y`. Each side is described in its *own* frame, mirrored for
//! the right side so that both read like the left one: own `y` grows
//! towards that side's field side (outwards).

use super::error::GeometryError;
use super::profile::{CurveOptions, Profile, ProfileCurve, crossing};

/// How the two wheels sit on the axle.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub enum WheelSpacing {
    /// Back-to-back distance between the inner faces of the wheels, m, with
    /// the flange back's lateral coordinate in the wheel profile, m (−0.070
    /// for SIMPACK-standard S1002 profiles: the tape circle is 70 mm from
    /// the flange back).
    BackToBack {
        /// Distance between the flange backs, m (1.360 standard gauge).
        distance: f64,
        /// Wheel-profile `y` of the flange back, m (−0.070 standard).
        flange_back_y: f64,
    },
    /// Distance between the tape circles (profile origins), m (1.500 for
    /// S1002 on a 1.360 m back-to-back).
    TapeCircles {
        /// Distance between the two wheel-profile origins, m.
        distance: f64,
    },
}

impl WheelSpacing {
    /// Axle coordinate of the wheel profile's origin (tape circle), m.
    pub fn tape_circle_offset(&self) -> f64 {
        match *self {
            WheelSpacing::BackToBack { distance, flange_back_y } => 0.5 * distance - flange_back_y,
            WheelSpacing::TapeCircles { distance } => 0.5 * distance,
        }
    }
}

/// Track and wheelset set-up of a contact-geometry calculation.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ContactSetup {
    /// Track gauge, m (1.435), measured between the rails' gauge faces
    /// `gauge_depth` below the rail top.
    pub gauge: f64,
    /// Depth below the rail top at which the gauge is measured, m (0.014).
    pub gauge_depth: f64,
    /// Rotation applied to the rail profiles (rad, positive tilts the head
    /// towards the track centre): `atan(1/40)` lays an upright rail at 1:40;
    /// 0 for profiles already inclined (e.g. the Manchester benchmark's
    /// `MBench_UIC60_v3.prr`). See [`Profile::estimate_cant`].
    pub rail_rotation: f64,
    /// Wheel positions on the axle.
    pub wheel_spacing: WheelSpacing,
    /// Nominal rolling radius at the tape circle, m (0.46).
    pub nominal_radius: f64,
    /// Profile smoothing and trimming.
    #[serde(skip)]
    pub curve: CurveOptions,
}

impl Default for ContactSetup {
    /// Standard gauge 1435 mm at 14 mm, rails inclined 1:40, back-to-back
    /// 1360 mm with the flange back at −70 mm, r = 0.46 m.
    fn default() -> Self {
        Self {
            gauge: 1.435,
            gauge_depth: 0.014,
            rail_rotation: (1.0f64 / 40.0).atan(),
            wheel_spacing: WheelSpacing::BackToBack { distance: 1.360, flange_back_y: -0.070 },
            nominal_radius: 0.46,
            curve: CurveOptions::default(),
        }
    }
}

impl ContactSetup {
    /// Checks that every number is in a physical range.
    pub fn validate(&self) -> Result<(), GeometryError> {
        let check = |name, value: f64, ok: bool, allowed| {
            if ok && value.is_finite() { Ok(()) } else { Err(GeometryError::InvalidParameter { name, value, allowed }) }
        };
        check("gauge", self.gauge, self.gauge > 0.3 && self.gauge < 3.0, "0.3 m < gauge < 3 m")?;
        check("gauge_depth", self.gauge_depth, self.gauge_depth >= 0.0 && self.gauge_depth < 0.05, "0 ≤ depth < 0.05 m")?;
        check("rail_rotation", self.rail_rotation, self.rail_rotation.abs() < 0.2, "|rotation| < 0.2 rad")?;
        check("nominal_radius", self.nominal_radius, self.nominal_radius > 0.05 && self.nominal_radius < 2.0, "0.05 m < r < 2 m")?;
        let y0 = self.wheel_spacing.tape_circle_offset();
        check("wheel spacing", 2.0 * y0, y0 > 0.1 && y0 < 2.0, "tape-circle distance between 0.2 m and 4 m")?;
        Ok(())
    }
}

/// One side's wheel and rail, placed, in that side's own frame.
#[derive(Debug, Clone)]
pub struct SideGeometry {
    /// The smoothed wheel profile (wheel profile coordinates).
    pub wheel: ProfileCurve,
    /// The smoothed, inclined rail profile (rail top at z = 0).
    pub rail: ProfileCurve,
    /// The inclined rail polyline as placed (rail profile coordinates), for plots.
    pub rail_points: Vec<[f64; 2]>,
    /// Axle coordinate of the wheel profile origin, m.
    pub wheel_offset: f64,
    /// Own-frame lateral coordinate of the rail profile origin, m.
    pub rail_offset: f64,
    /// Nominal radius at the wheel profile origin, m.
    pub radius: f64,
}

impl SideGeometry {
    /// Places one side's profiles according to the set-up.
    pub fn new(wheel: &Profile, rail: &Profile, setup: &ContactSetup) -> Result<Self, GeometryError> {
        setup.validate()?;
        let inclined = rail.rotated(setup.rail_rotation);
        let (ztop, ytop, _, _) = inclined.z_extremes();
        let inclined = inclined.shifted(0.0, -ztop);
        let yg = crossing(&inclined.points, setup.gauge_depth, ytop, -1.0)
            .ok_or(GeometryError::GaugePointNotFound { depth_m: setup.gauge_depth })?;
        let to_geom = |e: super::error::ProfileError| GeometryError::Profile(e.to_string());
        let rail_curve = inclined.curve(&setup.curve).map_err(to_geom)?;
        let wheel_curve = wheel.curve(&setup.curve).map_err(to_geom)?;
        Ok(Self {
            wheel: wheel_curve,
            rail: rail_curve,
            rail_points: inclined.points,
            wheel_offset: setup.wheel_spacing.tape_circle_offset(),
            rail_offset: 0.5 * setup.gauge - yg,
            radius: setup.nominal_radius,
        })
    }
}
