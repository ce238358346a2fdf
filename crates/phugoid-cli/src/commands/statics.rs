//! `phugoid statics`: the static-stability values of an aircraft with a `[statics]` section at
//! its condition and cg (notes ch. 5, 8): neutral and manoeuvre points stick fixed and free,
//! the static and manoeuvre margins, Cmα, Cmδ, dδe/dα, dδe/dn, dFe/dn and the tail load.
//!
//! Each value names the formula and data it came from; a value that needs data the aircraft
//! lacks (the wing-fuselage data, the elevator hinge data, Cmq, the cg) is absent (`null` in
//! JSON) with a note saying what is missing, never a guess. The cg is `--cg` (global), else
//! the condition's `xcg`. The values are the library's `phugoid::statics::StaticsReport` (shared with the
//! Python module's `Statics.report()`); this module prints them.

use crate::Global;
use crate::failure::{CommandResult, Failure};
use crate::resolve::{self, Selected};
use crate::table::{Table, sig};
use anyhow::anyhow;
use phugoid::aircraft::statics::StaticsData;
use std::io::Write as _;

/// Arguments of `phugoid statics`.
#[derive(clap::Args)]
#[command(after_help = "\
Values that need data the aircraft does not give are absent, with a note naming the data.
The cg is --cg X (x/c aft of the leading edge of the MAC), else the condition's xcg.

Examples:
  phugoid statics illustrative-tailplane
  phugoid statics illustrative-tailplane --cg 0.35 --json
  phugoid statics citation-ii")]
pub struct Args {
    /// Built-in name or file with a [statics] section, optionally with `:condition`.
    pub aircraft: String,
}

/// The `[statics]` section of `selected`, or a data error that says there is none.
pub fn statics_of(selected: &Selected) -> Result<&StaticsData, Failure> {
    selected.aircraft.statics.as_ref().ok_or_else(|| {
        Failure::Data(anyhow!(
            "aircraft '{}' has no [statics] section (docs/aircraft-format.md); the built-ins with one are citation-ii and illustrative-tailplane",
            selected.origin
        ))
    })
}

/// The cg of the command: the condition's `xcg` (which `--cg` has set), or what is missing.
pub fn cg_of(selected: &Selected) -> Result<f64, String> {
    selected
        .condition()
        .x_cg()
        .ok_or_else(|| "needs the cg: give --cg X or the condition's xcg".to_string())
}

/// Run `phugoid statics`.
pub fn run(args: Args, global: Global) -> CommandResult {
    let selected = resolve::select(&args.aircraft)?;
    let statics = statics_of(&selected)?;
    let c = selected.condition();
    let report = statics.report(&selected.aircraft.name, c);
    if global.json {
        let text = serde_json::to_string_pretty(&report).map_err(anyhow::Error::from)?;
        outln!("{text}");
        return Ok(());
    }
    outln!("{} — {} (static stability, notes ch. 5 and 8)", report.aircraft, report.condition);
    if let Some(s) = &report.source {
        outln!("data: {s}");
    }
    outln!();
    let mut t = Table::new(["quantity", "key", "value", "unit", "from"]);
    let mut notes = Vec::new();
    for v in &report.values {
        let shown = match (v.value, &v.note) {
            (Some(x), _) => sig(x, 5),
            (None, Some(n)) => {
                notes.push(format!("{}: {n}", v.key));
                "—".into()
            }
            (None, None) => "—".into(),
        };
        t.row([
            v.quantity.to_string(),
            v.key.to_string(),
            shown,
            v.unit.to_string(),
            v.from.to_string(),
        ]);
    }
    out!("{}", t.render());
    if !notes.is_empty() {
        outln!();
        outln!("absent (— above):");
        for n in notes {
            outln!("  {n}");
        }
    }
    Ok(())
}
