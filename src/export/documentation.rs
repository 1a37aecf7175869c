//! documentation/index.html: the [`Datasheet`] rendered into
//! `fmu-template/index.html` (plain HTML with a little CSS, readable offline).

use super::datasheet::{Datasheet, TrackSheet, VariableRow};
use crate::simulation::Variable;
use crate::vehicle::Description;

const TEMPLATE: &str = include_str!("../../fmu-template/index.html");

/// Escapes text for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The documentation page of `desc` with its variable table `vars` and `guid`.
pub fn documentation_html(desc: &Description, vars: &[Variable], guid: &str) -> String {
    match Datasheet::new(desc, vars, guid) {
        Ok(sheet) => datasheet_html(&sheet),
        Err(e) => TEMPLATE
            .replace("{{name}}", &esc(&desc.name))
            .replace("{{description}}", &format!("invalid vehicle: {}", esc(&e.to_string())))
            .replace("{{version}}", env!("CARGO_PKG_VERSION"))
            .replace("{{summary}}", "")
            .replace("{{coupling}}", "")
            .replace("{{interface}}", "")
            .replace("{{assumptions}}", "")
            .replace("{{not_modelled}}", "")
            .replace("{{topology}}", "")
            .replace("{{variables}}", ""),
    }
}

/// The page of one datasheet.
pub fn datasheet_html(s: &Datasheet) -> String {
    let c = s.counts;
    let summary = format!(
        "<dl class=\"summary\">\n<dt>model name</dt><dd>{}</dd>\n<dt>GUID</dt><dd><code>{}</code></dd>\n\
         <dt>railfmu</dt><dd>{}</dd>\n<dt>FMI</dt><dd>{} co-simulation, model identifier <code>{}</code></dd>\n\
         <dt>equations</dt><dd>{} model, running {}</dd>\n\
         <dt>variables</dt><dd>{} ({} parameters, {} calculated parameters, {} inputs, {} outputs)</dd>\n<dt>source of the numbers</dt><dd>{}</dd>\n</dl>",
        esc(&s.model_name),
        esc(&s.guid),
        esc(&s.railfmu_version),
        esc(&s.fmi_version),
        esc(&s.model_identifier),
        esc(&s.model),
        esc(&s.direction),
        c.total,
        c.parameters,
        c.calculated_parameters,
        c.inputs,
        c.outputs,
        esc(if s.reference.is_empty() { "not given" } else { &s.reference })
    );
    let summary = match &s.track {
        Some(t) => summary.replace(
            "<dt>variables</dt>",
            &format!("<dt>track</dt><dd>{} (embedded: see Topology)</dd>\n<dt>variables</dt>", esc(&t.summary())),
        ),
        None => summary,
    };
    let mut interface = String::new();
    for (title, causality) in [("Inputs", "input"), ("Outputs", "output")] {
        interface.push_str(&format!("<h3>{title}</h3>\n"));
        interface.push_str(&variables_html(s.rows(causality), false));
    }
    let mut topology = html_table(
        &["wheelset", "name", "x (m)", "mass (kg)", "r0 (m)", "λ", "W (N)"],
        s.wheelset_rows(" (independently rotating wheels)"),
        &[2, 3, 4, 5, 6],
    );
    if !s.bodies.is_empty() {
        topology.push_str(&html_table(&["body", "x (m)", "mass (kg)", "freedoms"], s.body_rows(), &[1, 2]));
    }
    topology.push_str(
        "<p>Suspension elements: each is one row of the compatibility matrix (its extension as a combination of \
         the coordinates, plus its strain per unit curvature κ), with a stiffness and a damping.</p>\n",
    );
    topology.push_str(&html_table(
        &["element", "kind", "connects", "stiffness", "damping", "row"],
        s.element_rows("damper in series with"),
        &[3, 4],
    ));
    if let Some(t) = &s.track {
        topology.push_str(
            "<h3>Embedded track</h3>\n<p>The track this FMU runs by itself (the <code>[track]</code> of \
             <code>resources/vehicle.toml</code>), from s = 0 under the leading wheelset; beyond the last section the last \
             section continues. The inputs <code>track.curvature</code>, <code>track.cant</code> and <code>track.y0</code> \
             add to it.</p>\n",
        );
        topology.push_str(&html_table(&TrackSheet::HEADER, t.section_rows(), &[2, 3, 4, 5]));
        topology.push_str(&format!("<p>Lateral irregularity: {}.</p>\n", esc(&t.irregularity_text)));
    }
    TEMPLATE
        .replace("{{name}}", &esc(&s.model_name))
        .replace("{{description}}", &esc(&s.description))
        .replace("{{version}}", &esc(&s.railfmu_version))
        .replace("{{summary}}", &summary)
        .replace("{{coupling}}", &list_html(&s.coupling))
        .replace("{{interface}}", &interface)
        .replace("{{assumptions}}", &list_html(&s.assumptions))
        .replace("{{not_modelled}}", &list_html(&s.not_modelled))
        .replace("{{topology}}", &topology)
        .replace("{{variables}}", &all_variables_html(s))
}

/// The table of every variable, after a note on the Booleans if there are any.
fn all_variables_html(s: &Datasheet) -> String {
    let mut out = String::new();
    if s.variables.iter().any(|r| r.var_type == "Boolean") {
        out.push_str(
            "<p>Type <code>Boolean</code> (the flange contact flags, variability <code>discrete</code>): read with \
             <code>fmi2GetBoolean</code>, which gives fmi2True or fmi2False; <code>fmi2GetReal</code> refuses them. A Boolean \
             has no unit.</p>\n",
        );
    }
    out.push_str(&variables_html(s.variables.iter(), true));
    out
}

fn list_html(items: &[String]) -> String {
    let mut s = String::from("<ul>\n");
    for i in items {
        s.push_str(&format!("<li>{}</li>\n", esc(i)));
    }
    s.push_str("</ul>\n");
    s
}

/// A table of `rows` (text cells, escaped here); columns in `numeric` are right-aligned.
fn html_table(header: &[&str], rows: Vec<Vec<String>>, numeric: &[usize]) -> String {
    let mut s = String::from("<table>\n<tr>");
    for h in header {
        s.push_str(&format!("<th>{}</th>", esc(h)));
    }
    s.push_str("</tr>\n");
    for r in rows {
        s.push_str("<tr>");
        for (i, c) in r.iter().enumerate() {
            if numeric.contains(&i) {
                s.push_str(&format!("<td class=\"num\">{}</td>", esc(c)));
            } else {
                s.push_str(&format!("<td>{}</td>", esc(c)));
            }
        }
        s.push_str("</tr>\n");
    }
    s.push_str("</table>\n");
    s
}

/// The variable table; `all` adds value reference, causality and variability.
/// The type column is the element of the ScalarVariable (`Real`, `Boolean`);
/// a Boolean has no unit.
fn variables_html<'a>(rows: impl Iterator<Item = &'a VariableRow>, all: bool) -> String {
    let mut s = String::from("<table>\n<tr><th>#</th><th>name</th><th>type</th>");
    if all {
        s.push_str("<th>vr</th><th>causality</th><th>variability</th>");
    }
    s.push_str("<th>unit</th><th>start</th><th>description</th></tr>\n");
    for r in rows {
        s.push_str(&format!("<tr><td class=\"num\">{}</td><td><code>{}</code></td><td>{}</td>", r.index, esc(&r.name), esc(&r.var_type)));
        if all {
            s.push_str(&format!("<td class=\"num\">{}</td><td>{}</td><td>{}</td>", r.value_reference, r.causality, r.variability));
        }
        s.push_str(&format!(
            "<td>{}</td><td class=\"num\">{}</td><td>{}</td></tr>\n",
            esc(&r.unit),
            esc(&r.start_text()),
            esc(&r.description)
        ));
    }
    s.push_str("</table>\n");
    s
}
