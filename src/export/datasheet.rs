//! What a partner needs to know about one FMU, gathered once from the
//! vehicle description and its variable table: the summary, the topology,
//! the model's assumptions and limits, the coupling interface and every
//! variable. `documentation/index.html` (see [`documentation_html`]) and
//! `railfmu inspect` ([`Datasheet::text`]) both render this one structure,
//! so the page and the terminal cannot tell different stories.
//!
//! ```
//! use railfmu::{export, vehicle};
//! let desc = vehicle::load("wickens-three-axle").unwrap();
//! let vars = export::variable_table(&desc).unwrap();
//! let sheet = export::Datasheet::new(&desc, &vars, &desc.guid()).unwrap();
//! assert_eq!(sheet.wheelsets.len(), 3);
//! assert!(sheet.text().contains("track.curvature"));
//! ```
//!
//! [`documentation_html`]: super::documentation_html

use super::model_description::{MODEL_IDENTIFIER, declared_unit};
use crate::simulation::variables::is_nonlinear;
use crate::simulation::{Causality, DIVERGENCE_LIMIT, VarType, Variability, Variable};
use crate::track::{Section, SectionSpec, SynthesisOptions, TrackSpec};
use crate::vehicle::{Assembly, Description, Direction, ElementKind, SolverMethod, VehicleError};
use serde::Serialize;

/// One row of the variable table, as text and numbers for display.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariableRow {
    /// 1-based index in ModelVariables.
    pub index: usize,
    /// Structured FMI name.
    pub name: String,
    /// FMI type, as the element inside the ScalarVariable is named: `Real`
    /// or (the nonlinear model's flange flags) `Boolean`.
    pub var_type: String,
    /// Value reference.
    pub value_reference: u32,
    /// `parameter`, `calculatedParameter`, `input` or `output`.
    pub causality: String,
    /// `fixed`, `tunable`, `continuous` or (a Boolean output) `discrete`, as in modelDescription.xml.
    pub variability: String,
    /// SI unit; `1` for a dimensionless Real, empty for a Boolean (FMI
    /// gives a Boolean no unit).
    pub unit: String,
    /// Start value, where FMI gives one (independent parameters and
    /// inputs; none for a calculated parameter or an output); a Boolean's
    /// as 1 (true) or 0 (false).
    pub start: Option<f64>,
    /// What it is, with its sign convention.
    pub description: String,
}

impl VariableRow {
    /// The row of `v`, the `index`-th variable (1-based).
    pub fn of(index: usize, v: &Variable) -> VariableRow {
        VariableRow {
            index,
            name: v.name.clone(),
            var_type: v.var_type.fmi_name().into(),
            value_reference: v.vr,
            causality: v.causality.fmi_name().into(),
            variability: v.fmi_variability().into(),
            unit: match v.var_type {
                VarType::Boolean => String::new(),
                VarType::Real => declared_unit(v).into(),
            },
            start: v.declared_start(),
            description: v.description.clone(),
        }
    }

    /// The start value for display: a number, `true`/`false` for a
    /// Boolean, empty when there is none.
    pub fn start_text(&self) -> String {
        match (self.start, self.var_type.as_str()) {
            (None, _) => String::new(),
            (Some(s), "Boolean") => if s != 0.0 { "true" } else { "false" }.into(),
            (Some(s), _) => num(s),
        }
    }
}

/// A wheelset of the topology.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WheelsetRow {
    /// Its number in the FMI names (`wheelset[1]` leads).
    pub number: usize,
    /// Name in the vehicle file.
    pub name: String,
    /// Longitudinal position, m, positive forward.
    pub x: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Nominal rolling radius r0, m.
    pub r0: f64,
    /// Conicity λ.
    pub lambda: f64,
    /// Axle load W, N.
    pub axle_load: f64,
    /// Independently rotating wheels.
    pub independent_wheels: bool,
}

/// A body (car body, bogie frame …) of the topology.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BodyRow {
    /// Name.
    pub name: String,
    /// Longitudinal position of its centre of mass, m.
    pub x: f64,
    /// Mass, kg.
    pub mass: f64,
    /// Its freedoms among y, phi, psi.
    pub freedoms: Vec<String>,
}

/// A suspension element of the topology.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ElementRow {
    /// Name.
    pub name: String,
    /// `lateral`, `yaw`, `roll` or `row`.
    pub kind: String,
    /// What it connects, e.g. `w1 – body` or `w1 – track`.
    pub connects: String,
    /// Its row of the compatibility matrix, e.g. `+1·w1.y −1·body.y`.
    pub row: String,
    /// Stiffness (N/m or N·m/rad).
    pub stiffness: f64,
    /// Damping (N·s/m or N·m·s/rad).
    pub damping: f64,
    /// Stiffness in series with the damper, if any.
    pub series_stiffness: Option<f64>,
}

/// One section of an embedded track.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrackSectionRow {
    /// Its number, counted from 1 as in `track.section[i]`.
    pub number: usize,
    /// `tangent`, `transition` or `curve`.
    pub kind: String,
    /// Distance of its start from the start of the track, m.
    pub start: f64,
    /// Length, m.
    pub length: f64,
    /// Radius of a curve, m (positive left).
    pub radius: Option<f64>,
    /// Cant of a curve, rad (positive raising the right rail).
    pub cant: Option<f64>,
    /// Shapes of a transition's curvature and cant ramps.
    pub shape: Option<String>,
}

/// The track an FMU carries: its vehicle file's `[track]`, which the FMU
/// runs by itself and to which its `track.*` inputs add.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TrackSheet {
    /// The sections in order; the last one continues beyond its end.
    pub sections: Vec<TrackSectionRow>,
    /// Radii of the circular curves, m, in order.
    pub curve_radii: Vec<f64>,
    /// Kind of the lateral irregularity: `none`, `spectrum` or `measured`.
    pub irregularity: String,
    /// The irregularity in words (spectrum and seed, or file and interpolation).
    pub irregularity_text: String,
    /// The measured alignment file, as the vehicle file names it (inside `resources/`).
    pub alignment_file: Option<String>,
    /// The spectrum of a synthesised irregularity and its seed.
    pub spectrum: Option<(String, u64)>,
}

impl TrackSheet {
    /// The sheet of the track description `spec`.
    pub fn new(spec: &TrackSpec) -> TrackSheet {
        let mut start = 0.0;
        let mut sections = Vec::new();
        for (i, sec) in spec.sections.iter().enumerate() {
            // The cant in rad as the track uses it (a `cant_mm` converted);
            // a section the track refuses shows what the file says.
            let resolved = sec.to_section(i + 1, spec.rail_centres).ok();
            let (kind, length, radius, cant, shape) = match (sec, resolved) {
                (SectionSpec::Tangent { length }, _) => ("tangent", *length, None, None, None),
                (SectionSpec::Transition { length, shape, cant_shape }, _) => {
                    let cant_shape = serde_plain(cant_shape);
                    ("transition", *length, None, None, Some(format!("curvature {}, cant {cant_shape}", shape.name())))
                }
                (SectionSpec::Curve { length, radius, cant, .. }, r) => {
                    let c = match r {
                        Some(Section::Curve { cant, .. }) => Some(cant),
                        _ => *cant,
                    };
                    ("curve", *length, Some(*radius), c, None)
                }
            };
            sections.push(TrackSectionRow { number: i + 1, kind: kind.into(), start, length, radius, cant, shape });
            start += length;
        }
        let curve_radii = sections.iter().filter_map(|r| r.radius).collect();
        let alignment_file = spec.alignment_file().map(|f| f.display().to_string());
        let (irregularity, irregularity_text) = match &spec.irregularity {
            None => ("none".to_string(), "none (perfect alignment)".to_string()),
            Some(i) => {
                let mut t = match (&i.spectrum, &alignment_file) {
                    (Some(name), _) => {
                        let d = SynthesisOptions::default();
                        format!(
                            "synthesised from the {} spectrum, seed {}, wavelengths {}–{} m, period {} m",
                            name.as_str(),
                            i.seed.unwrap_or(1),
                            num(i.wavelength_min.unwrap_or(d.wavelength_min)),
                            num(i.wavelength_max.unwrap_or(d.wavelength_max)),
                            num(i.length.unwrap_or(d.period))
                        )
                    }
                    (None, Some(f)) => format!(
                        "measured alignment from resources/{f} ({} interpolation, its s = 0 at {} m)",
                        serde_plain(&i.interpolation.unwrap_or_default()),
                        num(i.offset.unwrap_or(0.0))
                    ),
                    (None, None) => "(neither spectrum nor file)".to_string(),
                };
                if let Some(scale) = i.scale.filter(|s| *s != 1.0) {
                    t.push_str(&format!(", scaled by {}", num(scale)));
                }
                if let Some(st) = i.start {
                    t.push_str(&format!(", perfect before s = {} m, fading in over {} m", num(st), num(i.fade_in.unwrap_or(0.0))));
                }
                let kind = if i.spectrum.is_some() { "spectrum" } else { "measured" };
                (kind.to_string(), t)
            }
        };
        let spectrum = spec.irregularity.as_ref().and_then(|i| Some((i.spectrum?.as_str().to_string(), i.seed.unwrap_or(1))));
        TrackSheet { sections, curve_radii, irregularity, irregularity_text, alignment_file, spectrum }
    }

    /// One line: the sections, the curve radii and the kind of irregularity.
    pub fn summary(&self) -> String {
        let n = self.sections.len();
        let layout = match n {
            0 => "straight".to_string(),
            _ => {
                let end = self.sections.last().map_or(0.0, |r| r.start + r.length);
                format!("{n} section{} over {} m", if n == 1 { "" } else { "s" }, num(end))
            }
        };
        let curves = match self.curve_radii.len() {
            0 => "no curve".to_string(),
            _ => format!(
                "curve radi{} {} m",
                if self.curve_radii.len() == 1 { "us" } else { "i" },
                self.curve_radii.iter().map(|r| num(*r)).collect::<Vec<_>>().join(", ")
            ),
        };
        let irregularity = match (&self.alignment_file, &self.spectrum) {
            (Some(f), _) => format!("measured alignment from resources/{f}"),
            (None, Some((name, seed))) => {
                format!("alignment from the {name} spectrum (seed {seed})")
            }
            (None, None) => "perfect alignment".to_string(),
        };
        format!("{layout}, {curves}, {irregularity}")
    }

    /// The sections' table cells, shared by the terminal and the HTML page.
    pub fn section_rows(&self) -> Vec<Vec<String>> {
        let opt = |v: Option<f64>| v.map(num).unwrap_or_default();
        self.sections
            .iter()
            .map(|r| {
                vec![
                    format!("section[{}]", r.number),
                    r.kind.clone(),
                    num(r.start),
                    num(r.length),
                    opt(r.radius),
                    opt(r.cant),
                    r.shape.clone().unwrap_or_default(),
                ]
            })
            .collect()
    }

    /// Header of [`Self::section_rows`].
    pub const HEADER: [&'static str; 7] = ["section", "kind", "from s (m)", "length (m)", "radius (m)", "cant (rad)", "shape"];

    /// How the embedded track and the `track.*` inputs combine, in words.
    pub fn coupling_text(&self) -> String {
        format!(
            "This FMU carries a track ({}): with all track.* inputs at 0 it runs that track by itself. The leading wheelset \
             starts at s = 0 and travels s = ∫V dt; every wheelset meets the track at its own distance behind it (the \
             linear model applies curvature and cant at the vehicle's centre); beyond the last section the last section \
             continues. The inputs track.curvature, track.cant and track.y0 add to it.",
            self.summary()
        )
    }
}

/// A unit enum's name as serde writes it (`"linear"` → `linear`).
fn serde_plain<T: Serialize>(v: &T) -> String {
    toml::Value::try_from(v).ok().and_then(|t| t.as_str().map(str::to_string)).unwrap_or_default()
}

/// Number of variables by causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Default)]
pub struct Counts {
    /// Independent parameters.
    pub parameters: usize,
    /// Calculated parameters (formulas of the independent ones).
    pub calculated_parameters: usize,
    /// Inputs.
    pub inputs: usize,
    /// Outputs.
    pub outputs: usize,
    /// All.
    pub total: usize,
}

impl Counts {
    /// Counts the causalities of `rows`.
    pub fn of(rows: &[VariableRow]) -> Counts {
        let n = |c: &str| rows.iter().filter(|r| r.causality == c).count();
        Counts {
            parameters: n("parameter"),
            calculated_parameters: n("calculatedParameter"),
            inputs: n("input"),
            outputs: n("output"),
            total: rows.len(),
        }
    }
}

/// Everything the documentation page and `railfmu inspect` show.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Datasheet {
    /// Model name (the vehicle's name).
    pub model_name: String,
    /// The vehicle's description paragraph.
    pub description: String,
    /// Where its numbers come from.
    pub reference: String,
    /// The railfmu version that generated the sheet.
    pub railfmu_version: String,
    /// The FMU's GUID.
    pub guid: String,
    /// FMI version (always `2.0`, co-simulation).
    pub fmi_version: String,
    /// The model identifier (name of the binary).
    pub model_identifier: String,
    /// `linear` or `nonlinear`.
    pub model: String,
    /// `forward` or `reverse`.
    pub direction: String,
    /// Variables by causality.
    pub counts: Counts,
    /// Wheelsets, leading first.
    pub wheelsets: Vec<WheelsetRow>,
    /// Other bodies.
    pub bodies: Vec<BodyRow>,
    /// Suspension elements.
    pub elements: Vec<ElementRow>,
    /// The model's assumptions and validity limits, one statement each.
    pub assumptions: Vec<String>,
    /// What the model leaves out.
    pub not_modelled: Vec<String>,
    /// How a controller or host couples to the FMU.
    pub coupling: Vec<String>,
    /// Every variable in the order of modelDescription.xml.
    pub variables: Vec<VariableRow>,
    /// The track the FMU carries (the vehicle file's `[track]`), if any.
    pub track: Option<TrackSheet>,
}

impl Datasheet {
    /// The topology tables' cells, shared by the terminal and the HTML page:
    /// wheelsets (`irw` marks independently rotating wheels) …
    pub fn wheelset_rows(&self, irw: &str) -> Vec<Vec<String>> {
        self.wheelsets
            .iter()
            .map(|w| {
                vec![
                    format!("wheelset[{}]{}", w.number, if w.independent_wheels { irw } else { "" }),
                    w.name.clone(),
                    num(w.x),
                    num(w.mass),
                    num(w.r0),
                    num(w.lambda),
                    num(w.axle_load),
                ]
            })
            .collect()
    }

    /// … bodies …
    pub fn body_rows(&self) -> Vec<Vec<String>> {
        self.bodies.iter().map(|b| vec![b.name.clone(), num(b.x), num(b.mass), b.freedoms.join(", ")]).collect()
    }

    /// … and suspension elements (`series` words a series damper's spring).
    pub fn element_rows(&self, series: &str) -> Vec<Vec<String>> {
        self.elements
            .iter()
            .map(|e| {
                let k = match e.series_stiffness {
                    Some(ks) => format!("{} ({series} {})", num(e.stiffness), num(ks)),
                    None => num(e.stiffness),
                };
                vec![e.name.clone(), e.kind.clone(), e.connects.clone(), k, num(e.damping), e.row.clone()]
            })
            .collect()
    }

    /// The sheet of `desc` with its variable table `vars` and `guid`.
    pub fn new(desc: &Description, vars: &[Variable], guid: &str) -> Result<Datasheet, VehicleError> {
        let asm = desc.assemble()?;
        let variables: Vec<VariableRow> = vars.iter().enumerate().map(|(i, v)| VariableRow::of(i + 1, v)).collect();
        let nonlinear = is_nonlinear(desc);
        Ok(Datasheet {
            model_name: desc.name.clone(),
            description: desc.description.clone(),
            reference: desc.reference.clone(),
            railfmu_version: env!("CARGO_PKG_VERSION").into(),
            guid: guid.into(),
            fmi_version: "2.0".into(),
            model_identifier: MODEL_IDENTIFIER.into(),
            model: if nonlinear { "nonlinear" } else { "linear" }.into(),
            direction: match desc.direction {
                Direction::Forward => "forward",
                Direction::Reverse => "reverse",
            }
            .into(),
            counts: Counts::of(&variables),
            wheelsets: wheelsets(&asm),
            bodies: bodies(&asm),
            elements: elements(desc, &asm),
            assumptions: assumptions(desc, &asm),
            not_modelled: not_modelled(desc),
            coupling: coupling(desc, vars),
            variables,
            track: desc.track.as_ref().map(TrackSheet::new),
        })
    }

    /// The rows of one causality.
    pub fn rows(&self, causality: &str) -> impl Iterator<Item = &VariableRow> {
        self.variables.iter().filter(move |r| r.causality == causality)
    }

    /// The sheet as plain text for a terminal: summary, interface, then
    /// [`details_text`](Self::details_text).
    pub fn text(&self) -> String {
        format!("{}\n{}{}", self.summary_text(), interface_text(&self.variables), self.details_text())
    }

    /// Model name, GUID, versions and the number of variables by causality.
    pub fn summary_text(&self) -> String {
        let mut s = String::new();
        let line = |s: &mut String, t: &str| {
            s.push_str(t);
            s.push('\n');
        };
        line(&mut s, &format!("model        {}", self.model_name));
        if !self.description.is_empty() {
            line(&mut s, &format!("             {}", self.description));
        }
        line(&mut s, &format!("reference    {}", if self.reference.is_empty() { "not given" } else { &self.reference }));
        line(&mut s, &format!("GUID         {}", self.guid));
        line(&mut s, &format!("railfmu      {}", self.railfmu_version));
        line(&mut s, &format!("FMI          {} co-simulation, model identifier {}", self.fmi_version, self.model_identifier));
        line(&mut s, &format!("equations    {} model, running {}", self.model, self.direction));
        if let Some(t) = &self.track {
            line(&mut s, &format!("track        {}", t.summary()));
        }
        let c = self.counts;
        line(
            &mut s,
            &format!(
                "variables    {} ({} parameters, {} calculated parameters, {} inputs, {} outputs)",
                c.total, c.parameters, c.calculated_parameters, c.inputs, c.outputs
            ),
        );
        s
    }

    /// Coupling, topology, assumptions and parameters as text.
    pub fn details_text(&self) -> String {
        let mut s = String::new();
        let line = |s: &mut String, t: &str| {
            s.push_str(t);
            s.push('\n');
        };
        s.push_str("Coupling\n");
        for p in &self.coupling {
            line(&mut s, &format!("  - {p}"));
        }
        s.push_str("\nTopology\n");
        s.push_str(&table_text(&["wheelset", "name", "x (m)", "mass (kg)", "r0 (m)", "lambda", "W (N)"], self.wheelset_rows(" (IRW)")));
        if !self.bodies.is_empty() {
            s.push('\n');
            s.push_str(&table_text(&["body", "x (m)", "mass (kg)", "freedoms"], self.body_rows()));
        }
        s.push('\n');
        s.push_str(&table_text(&["element", "kind", "connects", "stiffness", "damping", "row"], self.element_rows("series")));
        if let Some(t) = &self.track {
            s.push_str("\nEmbedded track (the track.* inputs add to it)\n");
            s.push_str(&table_text(&TrackSheet::HEADER, t.section_rows()));
            line(&mut s, &format!("  irregularity: {}", t.irregularity_text));
        }
        s.push_str("\nAssumptions and validity\n");
        for a in &self.assumptions {
            line(&mut s, &format!("  - {a}"));
        }
        s.push_str("Not modelled\n");
        for a in &self.not_modelled {
            line(&mut s, &format!("  - {a}"));
        }
        s.push_str("\nParameters\n");
        s.push_str(&table_text(
            &["#", "name", "type", "variability", "unit", "start", "description"],
            self.variables
                .iter()
                .filter(|r| matches!(r.causality.as_str(), "parameter" | "calculatedParameter"))
                .map(|r| {
                    vec![
                        r.index.to_string(),
                        r.name.clone(),
                        r.var_type.clone(),
                        r.variability.clone(),
                        r.unit.clone(),
                        r.start_text(),
                        r.description.clone(),
                    ]
                })
                .collect(),
        ));
        s
    }
}

/// The inputs and outputs of `rows` as two text tables.
pub fn interface_text(rows: &[VariableRow]) -> String {
    let mut s = String::new();
    for (title, c) in [("Inputs", "input"), ("Outputs", "output")] {
        s.push_str(title);
        s.push('\n');
        s.push_str(&table_text(
            &["#", "name", "type", "unit", "start", "description"],
            rows.iter()
                .filter(|r| r.causality == c)
                .map(|r| {
                    vec![r.index.to_string(), r.name.clone(), r.var_type.clone(), r.unit.clone(), r.start_text(), r.description.clone()]
                })
                .collect(),
        ));
        s.push('\n');
    }
    s
}

/// A number for display: at most 12 significant digits, so that sums such
/// as 109092.10500000001 show as 109092.105.
pub fn num(v: f64) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let rounded: f64 = format!("{v:.11e}").parse().unwrap_or(v);
    format!("{rounded}")
}

/// A derived coefficient (of a compatibility row) for display: 6
/// significant digits, with its sign, `+` included, so that geometry such
/// as 1.28 − 0 shows as +1.28 and 7/24 as +0.291667.
pub fn signed(v: f64) -> String {
    let s = if v.is_finite() { format!("{}", format!("{v:.5e}").parse::<f64>().unwrap_or(v)) } else { format!("{v}") };
    if v >= 0.0 { format!("+{s}") } else { s }
}

/// A text table with columns padded to their widest cell (the last column
/// is not padded, so long descriptions just run on).
pub fn table_text(header: &[&str], rows: Vec<Vec<String>>) -> String {
    let ncol = header.len();
    let mut width: Vec<usize> = header.iter().map(|h| h.chars().count()).collect();
    for r in &rows {
        for (w, c) in width.iter_mut().zip(r) {
            *w = (*w).max(c.chars().count());
        }
    }
    let mut s = String::new();
    let mut put = |cells: Vec<&str>| {
        let mut l = String::from("  ");
        for (i, c) in cells.iter().enumerate() {
            l.push_str(c);
            if i + 1 < ncol {
                l.push_str(&" ".repeat(width[i] - c.chars().count() + 2));
            }
        }
        s.push_str(l.trim_end());
        s.push('\n');
    };
    put(header.to_vec());
    for r in &rows {
        put(r.iter().map(String::as_str).collect());
    }
    s
}

fn wheelsets(asm: &Assembly) -> Vec<WheelsetRow> {
    asm.wheelsets
        .iter()
        .enumerate()
        .map(|(k, w)| WheelsetRow {
            number: k + 1,
            name: w.name.clone(),
            x: w.x,
            mass: w.mass,
            r0: w.r0,
            lambda: w.lambda,
            axle_load: w.axle_load,
            independent_wheels: w.independent_wheels,
        })
        .collect()
}

fn bodies(asm: &Assembly) -> Vec<BodyRow> {
    asm.bodies
        .iter()
        .map(|b| BodyRow {
            name: b.name.clone(),
            x: b.x,
            mass: b.mass,
            freedoms: [(b.iy, "y"), (b.iphi, "phi"), (b.ipsi, "psi")]
                .iter()
                .filter(|(i, _)| i.is_some())
                .map(|(_, n)| n.to_string())
                .collect(),
        })
        .collect()
}

/// The owner (wheelset or body name) of coordinate `i`.
fn owner(asm: &Assembly, i: usize) -> String {
    let c = &asm.coords[i];
    match (c.wheelset, c.body) {
        (Some(k), _) => asm.wheelsets[k].name.clone(),
        (None, Some(b)) => asm.bodies[b].name.clone(),
        _ => c.name.clone(),
    }
}

fn elements(desc: &Description, asm: &Assembly) -> Vec<ElementRow> {
    asm.elements
        .iter()
        .map(|e| {
            let spec = desc.element.iter().find(|s| s.name == e.name);
            let kind = spec.map(|s| s.kind).unwrap_or(ElementKind::Row);
            let connects = match (kind, spec) {
                (ElementKind::Row, _) | (_, None) => {
                    // A written-out row connects whatever its coordinates belong to.
                    let mut owners: Vec<String> = Vec::new();
                    for (i, c) in e.row.iter().enumerate() {
                        let o = owner(asm, i);
                        if *c != 0.0 && !owners.contains(&o) {
                            owners.push(o);
                        }
                    }
                    if owners.len() == 1 {
                        owners.push("track".into());
                    }
                    owners.join(" – ")
                }
                (_, Some(s)) => format!("{} – {}", s.a.as_deref().unwrap_or("track"), s.b.as_deref().unwrap_or("track")),
            };
            let row: Vec<String> =
                e.row.iter().zip(&asm.coords).filter(|(c, _)| **c != 0.0).map(|(c, q)| format!("{}·{}", signed(*c), q.name)).collect();
            let mut row = row.join(" ");
            if e.curvature != 0.0 {
                row.push_str(&format!(" {}·κ", signed(e.curvature)));
            }
            ElementRow {
                name: e.name.clone(),
                kind: {
                    let base = match kind {
                        ElementKind::Lateral => "lateral",
                        ElementKind::Yaw => "yaw",
                        ElementKind::Roll => "roll",
                        ElementKind::Row => "row",
                    };
                    // what the nonlinear model adds (the linear one uses the
                    // tables' slopes at zero and no stops)
                    let mut extra = Vec::new();
                    if let Some(nl) = &e.nonlinear {
                        if let Some((c, k)) = nl.stop {
                            extra.push(format!("bump stop beyond ±{} at {}", num(c), num(k)));
                        }
                        if let Some(t) = &nl.spring {
                            extra.push(format!("spring table ({} points)", t.x.len()));
                        }
                        if let Some(t) = &nl.damper {
                            extra.push(format!("damper table ({} points)", t.x.len()));
                        }
                    }
                    if extra.is_empty() { base.to_string() } else { format!("{base}; {}", extra.join(", ")) }
                },
                connects,
                row,
                stiffness: e.stiffness,
                damping: e.damping,
                series_stiffness: e.series_stiffness,
            }
        })
        .collect()
}

fn assumptions(desc: &Description, asm: &Assembly) -> Vec<String> {
    let mut a = Vec::new();
    let contact = desc.contact.as_ref().filter(|_| is_nonlinear(desc));
    match contact {
        None => {
            a.push(
                "Linear model (Wickens 2003, §2.11, §6.4 and §9.2): A·q̈ + (B/V + D + G·V)·q̇ + (C + E)·q = Q(track), wheelsets in lateral \
                 displacement y and yaw ψ, other bodies in y, roll φ and yaw ψ as their freedoms allow."
                    .into(),
            );
            a.push(
                "Contact: linearised wheel–rail geometry of each wheelset (conicity λ, central contact angle δ0, contact-angle \
                 parameter ε) with gravitational stiffness; creep forces from Kalker's linear law (f11, f22, f23; f33 omitted) \
                 without saturation; gyroscopic coupling of the wheelset spin V/r0."
                    .into(),
            );
            a.push(format!(
                "Small displacements and angles (sin ψ ≈ ψ, cos ψ ≈ 1): valid while the wheelsets stay well inside the flangeway \
                 (about ±7–10 mm); there is no flange contact. A lateral displacement beyond ±{DIVERGENCE_LIMIT} m ends the run \
                 with fmi2Discard and Terminated = true."
            ));
            a.push(
                "Speed: any V > 0 m/s; the matrices follow a change of V between steps. Above the linear critical speed \
                 (`railfmu critical-speed`) motions grow without bound; the output stability.margin > 0 shows it at the current \
                 speed. Creep damping scales with 1/V, so very low speeds make the equations stiff."
                    .into(),
            );
        }
        Some(c) => {
            let placement = format!(
                "over ±{} mm of wheelset displacement in steps of {} mm, gauge {} m, back-to-back {} m, rail inclination {}",
                num(c.table_ymax * 1e3),
                num(c.table_step * 1e3),
                c.gauge,
                c.back_to_back,
                c.inclination
                    .map(|i| format!("{i} rad"))
                    .unwrap_or_else(|| "automatic: an inclined rail file as it is, an upright one at 1:40".into())
            );
            let two_point = "Two-point contact: each wheel has a tread and a flange-side contact point, and its load is shared \
                 between them by their Hertzian compliance (one vertical approach for both, each point loaded where the approach \
                 exceeds its gap), so the load moves onto the flange over a band of displacement instead of jumping; each point \
                 has its own radius, contact angle, creepages and creep forces, the wheel's forces are their sums. A wheel is in \
                 flange contact when a loaded point's contact angle exceeds 45°";
            let geometry = match (&c.table, &c.wheel, &c.rail) {
                (Some(t), _, _) => format!(
                    "contact functions from the contact table {} (resources/; computed at export from the wheel and rail \
                     profiles kept in resources/profiles/, {placement}, each wheelset's central rolling radius its r0). {two_point}",
                    t.list().join(", ")
                ),
                (None, Some(w), Some(r)) => format!(
                    "contact functions from the wheel profile {w} and the rail profile {r} (resources/; a table per distinct \
                     wheel radius {placement}). {two_point}"
                ),
                _ => format!(
                    "the wheelsets' linearised (coned) geometry r = r0 ± λ·y, δ = δ0 ± ε·y/l with small-angle trigonometry, \
                     and a flange spring of {} N/m beyond ±{} m (flange angle {:.4} rad in Nadal's limit)",
                    c.flange_stiffness, c.flange_clearance, c.flange_angle
                ),
            };
            a.push(format!(
                "Nonlinear model (Wickens 2003, §2.3, §3.5, §7.5–7.6) for large lateral motion, flange contact and creep \
                 saturation: {geometry}."
            ));
            let tabled = c.wheel.is_some() || c.table.is_some();
            let patch = if tabled {
                "contact patches from Hertz at each point's normal force"
            } else {
                "a fixed contact patch whose Kalker coefficients give the wheelsets' f11, f22, f23, f33"
            };
            a.push(format!(
                "Creep law {} at friction coefficient μ = {} (start of the input mu), shear modulus {} Pa, Poisson's ratio {}; \
                 {patch}. Wheelset spin Ω is a state driven by the torque input.",
                c.creep_law, c.mu, c.shear_modulus, c.poisson
            ));
            let loads = match c.load_height {
                None => "equal vertical wheel loads Q = W/2 (no load_height is given, so there is no weight transfer and no \
                         wheel lift)"
                    .to_string(),
                Some(h) => format!(
                    "vertical wheel loads from the wheelset's quasi-static roll equilibrium with the carried centre of mass at \
                     load_height = {} m above the rail top: Q_L + Q_R = W and l_L·Q_L − l_R·Q_R = M, M = h·F_s − r·m_w·(V²κ − gφ0) \
                     with F_s the lateral suspension force on the wheelset, so the loads shift between the wheels (weight \
                     transfer) under cant deficiency or excess; a wheel whose load falls to zero lifts, and the step ends with \
                     fmi2Discard and Terminated = true, the reason logged",
                    num(h)
                ),
            };
            let normal = if tabled { "N = Q/cos δ at a single point, shared by compliance in two-point contact" } else { "N = Q/cos δ" };
            a.push(format!(
                "Normal forces: {loads}; {normal} (rigid contact, the vertical components of the creep forces neglected). \
                 Suspension, inertia and body equations are those of the linear model, so body angles are small (sin ψ ≈ ψ)."
            ));
            let lift = if c.load_height.is_some() { ", a wheel lift" } else { "" };
            a.push(format!(
                "Speed: forward running, V > 0 m/s; in the creepages V below 0.1 m/s is taken as 0.1 m/s. A lateral \
                 displacement beyond the contact table{lift} or a non-finite state ends the run with fmi2Discard and \
                 Terminated = true."
            ));
        }
    }
    if asm.wheelsets.iter().any(|w| w.independent_wheels) {
        a.push("Wheelsets marked IRW have independently rotating wheels: no longitudinal creep coupling.".into());
    }
    a.push(
        "Coordinates are measured from the track centreline at each body's own position, yaw from the local track tangent; \
         on a curve the suspension is strained even with all coordinates zero. The track is rigid."
            .into(),
    );
    let integration = match (contact.is_some(), desc.solver.method) {
        (false, _) | (true, SolverMethod::DormandPrince) => "adaptive Dormand–Prince 5(4)".to_string(),
        (true, SolverMethod::Rosenbrock) => {
            "the linearly implicit Rosenbrock 2(3) method (L-stable, for the stiff low-speed regime)".to_string()
        }
        (true, SolverMethod::Auto) => format!(
            "adaptive Dormand–Prince 5(4), and below V = {} m/s, where the creep damping f/V makes the equations stiff, the \
             linearly implicit Rosenbrock 2(3) method",
            desc.solver.stiff_below
        ),
    };
    a.push(format!(
        "Integration: {integration}; relative tolerance from fmi2SetupExperiment (default 1e-6), landing exactly on every \
         communication point."
    ));
    a.push("All quantities are SI (m, rad, s, kg, N).".into());
    a
}

/// What the model leaves out; for the nonlinear model as the module docs of
/// `dynamics::nonlinear` list it ("Not modelled"), with what this vehicle's
/// `[contact]` selects.
fn not_modelled(desc: &Description) -> Vec<String> {
    let contact = desc.contact.as_ref().filter(|_| is_nonlinear(desc));
    let mut v: Vec<String> = if let Some(c) = contact {
        let mut v = vec![match c.load_height {
            None => "weight transfer and wheel lift (no load_height given: each wheel carries W/2)".to_string(),
            Some(h) => format!(
                "body roll in the weight transfer (the carried mass is taken as rigid in roll, its centre of mass at \
                 load_height = {} m)",
                num(h)
            ),
        }];
        if c.wheel.is_some() || c.table.is_some() {
            v.push(
                "the elasticity of the contact beyond sharing the load (the rigid contact table gives roll, height and the gaps)".into(),
            );
            v.push("more than two contact points per wheel".into());
        } else {
            v.push("two-point contact (the linearised geometry has one contact point per wheel; the flange is a spring)".into());
        }
        v.extend([
            "large yaw angles (the contact functions are those at ψ = 0 and the kinematics use small angles)".to_string(),
            "the lateral velocity of the rails (ẏ0) in the creepages".to_string(),
            "the torque on independently rotating wheels".to_string(),
        ]);
        v
    } else {
        vec![
            "creep saturation (forces grow linearly with creepage)".into(),
            "flange contact, two-point contact and derailment".into(),
            "the wheelsets' roll and vertical freedoms (they follow y through the contact geometry)".into(),
        ]
    };
    v.extend([
        "longitudinal freedom of the wheelsets and the vehicle's longitudinal dynamics (V is imposed)".to_string(),
        "vertical dynamics, track flexibility, wear, aerodynamics".to_string(),
    ]);
    v
}

fn coupling(desc: &Description, vars: &[Variable]) -> Vec<String> {
    let mut c = vec![
        "Co-simulation with a variable communication step; inputs are held constant over each step \
         (canInterpolateInputs = false): set them before fmi2DoStep."
            .to_string(),
    ];
    let inputs: Vec<&str> = vars.iter().filter(|v| v.causality == Causality::Input).map(|v| v.name.as_str()).collect();
    c.push(format!("Inputs ({}): {}; units and sign conventions in the Inputs table.", inputs.len(), inputs.join(", ")));
    if let Some(t) = &desc.track {
        c.push(TrackSheet::new(t).coupling_text());
    }
    for v in vars.iter().filter(|v| v.causality == Causality::Parameter && v.variability == Variability::Tunable) {
        let unit = if v.unit.is_empty() { "1" } else { v.unit.as_str() };
        c.push(format!("Tunable parameter {} [{unit}], may change between steps: {}", v.name, v.description));
    }
    c.push(
        "Sign conventions: x forward, y lateral (+y to the left), z down; yaw ψ positive when the front moves \
         towards +y; roll φ such that a point a distance d below a centre of mass moves laterally by y − d·φ."
            .into(),
    );
    if desc.direction == Direction::Reverse {
        c.push(
            "This vehicle runs in reverse: it is the vehicle file turned by 180° (Wickens §9.2); the coordinates keep the \
             sign conventions of the track axes."
                .into(),
        );
    }
    let booleans: Vec<&str> = vars.iter().filter(|v| v.var_type == VarType::Boolean).map(|v| v.name.as_str()).collect();
    if let (Some(first), Some(last)) = (booleans.first(), booleans.last()) {
        c.push(format!(
            "Boolean outputs ({}: {first} … {last}, the flange contact flags, variability discrete): read them with \
             fmi2GetBoolean; fmi2GetReal refuses them. Every other variable is a Real.",
            booleans.len()
        ));
    }
    c.push(
        "Outputs with direct feedthrough from inputs are listed with their dependencies in modelDescription.xml \
         (ModelStructure/Outputs); coordinates and rates are states."
            .into(),
    );
    c
}

#[cfg(test)]
mod tests {
    use super::{num, signed};

    #[test]
    fn numbers_show_their_meaningful_digits() {
        // The coach's semi-wheelbase 1.28 m as computed in a row (1.28 − 0
        // in floating point), 0.8275 − 0.6, and 7/24: digits by hand.
        assert_eq!(signed(1.2799999999999994), "+1.28");
        assert_eq!(signed(-1.2799999999999994), "-1.28");
        assert_eq!(signed(0.22750000000000004), "+0.2275");
        assert_eq!(signed(7.0 / 24.0), "+0.291667");
        assert_eq!(signed(0.140094), "+0.140094");
        assert_eq!(signed(45.125), "+45.125");
        // A value keeps the digits of the vehicle file (the coach's axle
        // load (32000 + 2·2615 + 4·1813)·9.81/4 = 109092.105 N).
        assert_eq!(num((32000.0 + 2.0 * 2615.0 + 4.0 * 1813.0) * 9.81 / 4.0), "109092.105");
    }
}
