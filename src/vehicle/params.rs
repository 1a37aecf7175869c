//! Resolution of named parameters (which may be expressions of each other).

use super::{Description, Value, VehicleError};
use crate::expr::Expr;
use std::collections::BTreeMap;

/// The numeric values of a description's named parameters.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    values: BTreeMap<String, f64>,
}

impl Params {
    /// Evaluates every parameter of `desc`, following references between
    /// parameters and refusing cycles.
    pub fn resolve(desc: &Description) -> Result<Params, VehicleError> {
        let mut parsed = BTreeMap::new();
        for (name, p) in &desc.parameters {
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
            let mut stack = Vec::new();
            eval_param(name, &parsed, &mut values, &mut stack)?;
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

fn eval_param(
    name: &str,
    parsed: &BTreeMap<String, Expr>,
    values: &mut BTreeMap<String, f64>,
    stack: &mut Vec<String>,
) -> Result<f64, VehicleError> {
    if let Some(v) = values.get(name) {
        return Ok(*v);
    }
    if stack.iter().any(|s| s == name) {
        stack.push(name.to_string());
        return Err(VehicleError::field(format!("parameter '{}'", stack[0]), format!("depends on itself: {}", stack.join(" -> "))));
    }
    let expr = &parsed[name];
    stack.push(name.to_string());
    for dep in expr.names() {
        if !parsed.contains_key(dep) {
            return Err(VehicleError::field(format!("parameter '{name}'.value"), format!("unknown parameter '{dep}'")));
        }
        eval_param(dep, parsed, values, stack)?;
    }
    stack.pop();
    let v = expr.eval(&|n| values.get(n).copied()).map_err(|e| VehicleError::field(format!("parameter '{name}'.value"), e.to_string()))?;
    values.insert(name.to_string(), v);
    Ok(v)
}
