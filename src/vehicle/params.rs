//! Resolution of named parameters (which may be expressions of each other).
//!
//! The references between parameters are followed with an explicit stack,
//! not by recursion, so that a long chain (`p2 = "p1"`, `p3 = "p2"` …)
//! cannot exhaust the thread's stack; the count of parameters is bounded by
//! [`crate::limits::MAX_PARAMETERS`].

use super::{Description, ParameterSpec, Value, VehicleError};
use crate::expr::Expr;
use std::collections::{BTreeMap, BTreeSet};

/// A parameter defined by a formula that names other parameters: the FMU
/// declares it a `calculatedParameter`, whose value follows them.
#[derive(Debug, Clone, PartialEq)]
pub struct Formula {
    /// The formula as written in the vehicle file, e.g. `(mb + 2*mf + 4*m)*9.81/4`.
    pub text: String,
    /// The independent parameters it depends on, directly or through other
    /// formulas, in name order.
    pub sources: Vec<String>,
}

/// The numeric values of a description's named parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    values: BTreeMap<String, f64>,
}

impl Params {
    /// Evaluates every parameter of `desc`, following references between
    /// parameters and refusing cycles.
    pub fn resolve(desc: &Description) -> Result<Params, VehicleError> {
        Params::resolve_table(&desc.parameters)
    }

    /// Evaluates a table of named values (numbers and formulas of each
    /// other, as in a vehicle file's `[parameters]`): the calculated
    /// parameters of an FMU from the values its independent ones have now.
    pub fn evaluate<'a>(values: impl IntoIterator<Item = (&'a str, Value)>) -> Result<Params, VehicleError> {
        let table = values
            .into_iter()
            .map(|(name, value)| (name.to_string(), ParameterSpec { value, unit: String::new(), description: String::new() }))
            .collect();
        Params::resolve_table(&table)
    }

    /// The parameters of `desc` defined by a formula that names at least one
    /// other parameter, with the independent parameters each depends on. A
    /// number, or a formula of numbers alone (`"1/3"`), is independent.
    pub fn formulas(desc: &Description) -> BTreeMap<String, Formula> {
        let names_of = |name: &str| -> Vec<String> {
            match desc.parameters.get(name).map(|p| &p.value) {
                Some(Value::Expr(s)) => Expr::parse(s).map(|e| e.names().into_iter().map(str::to_string).collect()).unwrap_or_default(),
                _ => Vec::new(),
            }
        };
        let mut out = BTreeMap::new();
        for (name, p) in &desc.parameters {
            let Value::Expr(text) = &p.value else { continue };
            if names_of(name).is_empty() {
                continue;
            }
            // Walk the references (explicit stack: a chain costs heap, not
            // stack); the leaves are the independent parameters.
            let (mut seen, mut sources, mut stack) = (BTreeSet::new(), BTreeSet::new(), names_of(name));
            while let Some(n) = stack.pop() {
                if !seen.insert(n.clone()) {
                    continue;
                }
                let deps = names_of(&n);
                if deps.is_empty() {
                    sources.insert(n);
                } else {
                    stack.extend(deps);
                }
            }
            sources.remove(name);
            out.insert(name.clone(), Formula { text: text.clone(), sources: sources.into_iter().collect() });
        }
        out
    }

    fn resolve_table(table: &BTreeMap<String, ParameterSpec>) -> Result<Params, VehicleError> {
        let limit = crate::limits::MAX_PARAMETERS;
        crate::limits::check_count(table.len(), limit, "MAX_PARAMETERS").map_err(|m| VehicleError::field("parameters", m))?;
        let mut parsed = BTreeMap::new();
        for (name, p) in table {
            if !is_identifier(name) {
                return Err(VehicleError::field(
                    format!("parameter '{name}'"),
                    "a parameter name must start with a letter or '_' and contain only letters, digits and '_'",
                ));
            }
            if !p.unit.is_empty() && super::units::base(&p.unit).is_none() {
                return Err(VehicleError::field(
                    format!("parameter '{name}'.unit"),
                    format!("unknown unit '{}'; allowed: {}", p.unit, super::units::allowed()),
                ));
            }
            let e = match &p.value {
                Value::Num(v) => Expr::Num(*v),
                Value::Expr(s) => Expr::parse(s).map_err(|e| VehicleError::field(format!("parameter '{name}'.value"), e.to_string()))?,
            };
            parsed.insert(name.clone(), e);
        }
        let mut values = BTreeMap::new();
        for name in parsed.keys() {
            eval_param(name, &parsed, &mut values)?;
        }
        Ok(Params { values })
    }

    /// The value of parameter `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.values.get(name).copied()
    }

    /// All parameters in name order.
    pub fn iter(&self) -> impl Iterator<Item = (&str, f64)> {
        self.values.iter().map(|(k, v)| (k.as_str(), *v))
    }

    /// Evaluates `value` (a field of the description at `field`).
    pub fn eval(&self, value: &Value, field: &str) -> Result<f64, VehicleError> {
        match value {
            Value::Num(v) if v.is_finite() => Ok(*v),
            Value::Num(v) => Err(VehicleError::field(field, format!("{v} is not a finite number"))),
            Value::Expr(s) => {
                let e = Expr::parse(s).map_err(|e| VehicleError::field(field, e.to_string()))?;
                e.eval(&|n| self.get(n)).map_err(|e| {
                    let known = self.values.keys().cloned().collect::<Vec<_>>().join(", ");
                    VehicleError::field(field, format!("{e} (defined parameters: {known})"))
                })
            }
        }
    }
}

fn is_identifier(s: &str) -> bool {
    let mut c = s.chars();
    matches!(c.next(), Some(ch) if ch.is_ascii_alphabetic() || ch == '_') && c.all(|ch| ch.is_ascii_alphanumeric() || ch == '_')
}

/// Evaluates parameter `name` and every parameter it depends on, deepest
/// first, into `values`. The path of parameters being evaluated is an
/// explicit stack (each entry: a name and how many of its dependencies are
/// done), so the depth of a chain costs heap, not stack; a name met again on
/// the path is a cycle.
fn eval_param<'a>(name: &'a str, parsed: &'a BTreeMap<String, Expr>, values: &mut BTreeMap<String, f64>) -> Result<f64, VehicleError> {
    let mut path: Vec<(&'a str, Vec<&'a str>, usize)> = Vec::new();
    let mut on_path: std::collections::BTreeSet<&'a str> = std::collections::BTreeSet::new();
    let push = |n: &'a str, path: &mut Vec<(&'a str, Vec<&'a str>, usize)>, on_path: &mut std::collections::BTreeSet<&'a str>| {
        on_path.insert(n);
        path.push((n, parsed[n].names(), 0));
    };
    if let Some(v) = values.get(name) {
        return Ok(*v);
    }
    push(name, &mut path, &mut on_path);
    while let Some((current, deps, next)) = path.last_mut() {
        let current: &'a str = current;
        if let Some(&dep) = deps.get(*next) {
            *next += 1;
            if !parsed.contains_key(dep) {
                return Err(VehicleError::field(format!("parameter '{current}'.value"), format!("unknown parameter '{dep}'")));
            }
            if values.contains_key(dep) {
                continue;
            }
            if on_path.contains(dep) {
                let mut chain: Vec<&str> = path.iter().map(|p| p.0).collect();
                chain.push(dep);
                return Err(VehicleError::field(format!("parameter '{}'", chain[0]), format!("depends on itself: {}", chain.join(" -> "))));
            }
            push(dep, &mut path, &mut on_path);
            continue;
        }
        let v = parsed[current]
            .eval(&|n| values.get(n).copied())
            .map_err(|e| VehicleError::field(format!("parameter '{current}'.value"), e.to_string()))?;
        values.insert(current.to_string(), v);
        on_path.remove(current);
        path.pop();
    }
    Ok(values[name])
}
