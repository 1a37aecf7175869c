//! Reading an FMU's modelDescription.xml: the attributes inspect shows and
//! compares, within [`MAX_XML_DEPTH`] levels and [`MAX_VARIABLES`]
//! variables. No entity is expanded (quick-xml knows only the five
//! predefined ones and character references), so a "billion laughs" file
//! is an error, not a flood.

use super::limits::{Limit, MAX_VARIABLES, MAX_XML_DEPTH};
use crate::export::datasheet::{Counts, VariableRow};
use quick_xml::events::{BytesStart, Event};
use serde::Serialize;

/// What modelDescription.xml says.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ModelDescriptionInfo {
    /// `fmiVersion`.
    pub fmi_version: String,
    /// `modelName`.
    pub model_name: String,
    /// `guid`.
    pub guid: String,
    /// `generationTool`, e.g. `railfmu 0.1.0`.
    pub generation_tool: String,
    /// `CoSimulation/@modelIdentifier`, if there is a CoSimulation element.
    pub model_identifier: Option<String>,
    /// Variables by causality.
    pub counts: Counts,
    /// The ScalarVariables in order.
    pub variables: Vec<VariableRow>,
}

/// Why modelDescription.xml cannot be read.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum XmlError {
    /// Not well-formed XML.
    #[error("XML error near byte {position}: {message}")]
    Syntax {
        /// Byte offset in the file.
        position: u64,
        /// The parser's message.
        message: String,
    },
    /// An attribute cannot be read.
    #[error("<{element} {attribute}>: {message}")]
    Attribute {
        /// The element.
        element: String,
        /// The attribute (empty when the attribute list itself is broken).
        attribute: String,
        /// The parser's message.
        message: String,
    },
    /// A required attribute is missing.
    #[error("<{element}> has no attribute {attribute}")]
    Missing {
        /// The element.
        element: String,
        /// The attribute.
        attribute: &'static str,
    },
    /// The root is not one `<fmiModelDescription>`.
    #[error("the root element is <{0}>, expected one <fmiModelDescription>")]
    Root(String),
    /// No element at all.
    #[error("no <fmiModelDescription> element (empty file?)")]
    Empty,
    /// The file ends inside an element.
    #[error("the file ends before </fmiModelDescription> (truncated?)")]
    Truncated,
    /// Elements nested deeper than [`MAX_XML_DEPTH`].
    #[error("<{element}> is nested {depth} levels deep, more than {}", Limit::XmlDepth)]
    TooDeep {
        /// The element that passes the limit.
        element: String,
        /// Its depth.
        depth: u64,
    },
    /// More ScalarVariables than [`MAX_VARIABLES`].
    #[error("more than {} ScalarVariables", Limit::Variables)]
    TooManyVariables,
    /// A value reference is not an unsigned 32-bit integer.
    #[error("<ScalarVariable valueReference=\"{0}\">: not an unsigned integer")]
    ValueReference(String),
    /// A start value does not fit its type.
    #[error("variable {variable}: start=\"{start}\" {why}")]
    Start {
        /// The variable.
        variable: String,
        /// The start as written.
        start: String,
        /// What is wrong.
        why: String,
    },
}

/// An attribute of `e` (named `element`), unescaped and normalised.
fn attribute(e: &BytesStart<'_>, element: &str, key: &'static str) -> Result<Option<String>, XmlError> {
    let err = |attribute: &str, message: String| XmlError::Attribute { element: element.into(), attribute: attribute.into(), message };
    match e.try_get_attribute(key) {
        Ok(Some(a)) => {
            a.normalized_value(quick_xml::XmlVersion::Explicit1_0).map(|v| Some(v.to_string())).map_err(|m| err(key, m.to_string()))
        }
        Ok(None) => Ok(None),
        Err(m) => Err(err("", m.to_string())),
    }
}

/// A required attribute of `e`.
fn required(e: &BytesStart<'_>, element: &str, key: &'static str) -> Result<String, XmlError> {
    attribute(e, element, key)?.ok_or_else(|| XmlError::Missing { element: element.into(), attribute: key })
}

/// The attributes of the root element.
fn read_root(e: &BytesStart<'_>, info: &mut ModelDescriptionInfo) -> Result<(), XmlError> {
    let el = "fmiModelDescription";
    info.fmi_version = required(e, el, "fmiVersion")?;
    info.model_name = required(e, el, "modelName")?;
    info.guid = required(e, el, "guid")?;
    info.generation_tool = attribute(e, el, "generationTool")?.unwrap_or_default();
    Ok(())
}

/// One ScalarVariable's row; its type and unit come from the element inside.
fn read_variable(e: &BytesStart<'_>, index: usize) -> Result<VariableRow, XmlError> {
    let el = "ScalarVariable";
    let vr = required(e, el, "valueReference")?;
    Ok(VariableRow {
        index,
        name: required(e, el, "name")?,
        var_type: String::new(),
        value_reference: vr.parse().map_err(|_| XmlError::ValueReference(vr.clone()))?,
        causality: attribute(e, el, "causality")?.unwrap_or_else(|| "local".into()),
        variability: attribute(e, el, "variability")?.unwrap_or_else(|| "continuous".into()),
        unit: String::new(),
        start: None,
        description: attribute(e, el, "description")?.unwrap_or_default(),
    })
}

/// The type element (`Real`, `Boolean`, …) inside a ScalarVariable: its
/// type, unit (a Real without one is dimensionless, `1`; the other types
/// have none in FMI 2.0) and start.
fn read_type(e: &BytesStart<'_>, element: &str, v: &mut VariableRow) -> Result<(), XmlError> {
    v.var_type = element.to_string();
    v.unit = match attribute(e, element, "unit")? {
        Some(u) => u,
        None if element == "Real" => "1".into(),
        None => String::new(),
    };
    if let Some(st) = attribute(e, element, "start")? {
        v.start = parse_start(element, &st).map_err(|why| XmlError::Start { variable: v.name.clone(), start: st.clone(), why })?;
    }
    Ok(())
}

/// Reads modelDescription.xml.
pub fn parse_model_description(xml: &str) -> Result<ModelDescriptionInfo, XmlError> {
    let mut r = quick_xml::Reader::from_str(xml);
    let mut info = ModelDescriptionInfo {
        fmi_version: String::new(),
        model_name: String::new(),
        guid: String::new(),
        generation_tool: String::new(),
        model_identifier: None,
        counts: Counts::default(),
        variables: Vec::new(),
    };
    let mut depth = 0u64;
    let mut seen_root = false;
    let mut in_variable = false;
    loop {
        let position = r.buffer_position();
        let ev = r.read_event().map_err(|e| XmlError::Syntax { position, message: e.to_string() })?;
        let (e, empty) = match ev {
            Event::Eof => break,
            Event::End(_) => {
                depth = depth.saturating_sub(1);
                in_variable &= depth >= 3;
                continue;
            }
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            _ => continue,
        };
        let name = e.name().as_ref().to_string();
        if depth + 1 > MAX_XML_DEPTH {
            return Err(XmlError::TooDeep { element: name, depth: depth + 1 });
        }
        if depth == 0 {
            if name != "fmiModelDescription" || seen_root {
                return Err(XmlError::Root(name));
            }
            seen_root = true;
            read_root(&e, &mut info)?;
        }
        match name.as_str() {
            "CoSimulation" => info.model_identifier = Some(required(&e, "CoSimulation", "modelIdentifier")?),
            "ScalarVariable" => {
                if info.variables.len() as u64 >= MAX_VARIABLES {
                    return Err(XmlError::TooManyVariables);
                }
                info.variables.push(read_variable(&e, info.variables.len() + 1)?);
                in_variable = !empty;
            }
            "Real" | "Integer" | "Boolean" | "String" | "Enumeration" if in_variable => {
                let v = info.variables.last_mut().expect("inside a ScalarVariable");
                read_type(&e, &name, v)?;
            }
            _ => {}
        }
        if !empty {
            depth += 1;
        }
    }
    if !seen_root {
        return Err(XmlError::Empty);
    }
    if depth != 0 {
        return Err(XmlError::Truncated);
    }
    info.counts = Counts::of(&info.variables);
    Ok(info)
}

/// The start value of a variable of type `element` as a number: a Real,
/// Integer or Enumeration start as written; a Boolean's (xs:boolean:
/// `true`, `false`, `1` or `0`) as 1 or 0, as the variable table holds it.
/// A String start has no number: None.
fn parse_start(element: &str, start: &str) -> Result<Option<f64>, String> {
    let st = start.trim();
    match element {
        "Boolean" => match st {
            "true" | "1" => Ok(Some(1.0)),
            "false" | "0" => Ok(Some(0.0)),
            _ => Err("is not a Boolean (true, false, 1 or 0)".into()),
        },
        "String" => Ok(None),
        _ => st.parse().map(Some).map_err(|_| format!("is not a number (the start of {element})")),
    }
}
