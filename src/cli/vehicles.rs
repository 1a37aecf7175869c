//! `railfmu vehicles`: the built-in vehicles.

use super::CliResult;
use railfmu::vehicle;

/// Arguments of `railfmu vehicles`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print the TOML description of this vehicle instead of the list.
    #[arg(long, value_name = "NAME")]
    pub show: Option<String>,
    /// Print JSON (with --show: the name and the TOML text).
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(args: &Args) -> CliResult {
    if let Some(name) = &args.show {
        let text = vehicle::builtin::get(name)
            .ok_or_else(|| format!("no built-in vehicle '{name}'; the built-in vehicles are: {}", vehicle::builtin::names().join(", ")))?;
        if args.json {
            println!("{}", serde_json::to_string_pretty(&serde_json::json!({"name": name, "toml": text}))?);
        } else {
            print!("{text}");
        }
        return Ok(());
    }
    let mut rows = Vec::new();
    for name in vehicle::builtin::names() {
        let d = vehicle::load(name)?;
        rows.push(serde_json::json!({
            "name": name,
            "description": d.description,
            "reference": d.reference,
            "wheelsets": d.wheelset.len(),
            "bodies": d.body.len(),
            "parameters": d.parameters.keys().collect::<Vec<_>>(),
            "default": name == vehicle::builtin::DEFAULT,
        }));
    }
    if args.json {
        println!("{}", serde_json::to_string_pretty(&rows)?);
    } else {
        for r in &rows {
            let star = if r["default"].as_bool() == Some(true) { " (default)" } else { "" };
            println!(
                "{}{star}\n    {}\n    {}",
                r["name"].as_str().unwrap_or(""),
                r["description"].as_str().unwrap_or(""),
                r["reference"].as_str().unwrap_or("")
            );
        }
    }
    Ok(())
}
