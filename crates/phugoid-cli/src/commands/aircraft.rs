//! `phugoid aircraft list` and `phugoid aircraft show <aircraft>`.
//!
//! `show` prints one condition under the aircraft file's own key names (`docs/aircraft-format.md`),
//! marking each value as given in the file, a format default, or derived, and the derived
//! quantities μc, μb, CL, W, ½ρV², Ve, c̄/V and b/V computed from m, ρ, V and the geometry
//! (notes §4-5). `--json` gives the same data: `geometry` and `condition` (with `symmetric`,
//! `asymmetric`) under the file's keys, `derived` with SI units in its key names, `origin`
//! (given/default/derived per key) and a `units` map for the file's keys.

use crate::Global;
use crate::failure::{CommandResult, Failure, print_out};
use crate::resolve::Selected;
use crate::table::{Table, sig};
use phugoid::aircraft::keys::{self, Kind, Section};
use phugoid::aircraft::lateral_controls::LATERAL_CONTROL_KEYS;
use phugoid::aircraft::statics::STATICS_KEYS;
use phugoid::aircraft::{
    Condition, ConditionRecord, DensitySource, DerivedQuantities, Provenance, database,
};
use serde::Serialize;
use std::collections::BTreeMap;
use std::fmt::Write;

/// The aircraft subcommands.
#[derive(clap::Subcommand)]
pub enum Command {
    /// List the built-in aircraft and their conditions.
    #[command(after_help = "Example:\n  phugoid aircraft list\n  phugoid aircraft list --json")]
    List,
    /// Show one aircraft condition: geometry, condition, derived quantities and derivatives.
    #[command(
        after_help = "Examples:\n  phugoid aircraft show citation-500\n  phugoid aircraft show \
                      citation-500:landing --json\n  phugoid aircraft show my-aircraft.toml:cruise"
    )]
    Show {
        /// Built-in name or file, optionally with `:condition` (e.g. citation-500:landing); a
        /// built-in name wins over a same-named file in the current directory: write ./NAME for the file.
        aircraft: String,
        /// Print the condition as a file in this notation instead of the table: delft (the
        /// notes'), etkin, or dimensional (with --axes, --primed, --units).
        #[arg(long, value_enum, value_name = "NOTATION")]
        notation: Option<ShowNotation>,
        /// With --notation dimensional: the axes of the derivatives and inertias.
        #[arg(long, value_enum, value_name = "AXES")]
        axes: Option<ShowAxes>,
        /// With --notation dimensional: L and N primed (inertia coupling included).
        #[arg(long)]
        primed: bool,
        /// With --notation dimensional: SI (m, kg, N) or US (ft, slug, lbf).
        #[arg(long, value_enum, value_name = "UNITS", ignore_case = true)]
        units: Option<ShowUnits>,
    },
}

/// The notations `aircraft show --notation` writes.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ShowNotation {
    /// The notes' notation (an aircraft file of the selected condition).
    Delft,
    /// Etkin & Reid's non-dimensional notation.
    Etkin,
    /// The dimensional derivatives of NASA CR-2144 and Nelson.
    Dimensional,
}

/// The axes of `--notation dimensional`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ShowAxes {
    /// Body axes (needs the condition's alpha0).
    Body,
    /// Stability axes (the default).
    Stability,
}

/// The units of `--notation dimensional`.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum ShowUnits {
    /// m, kg, N (the default).
    #[value(name = "SI")]
    Si,
    /// ft, slug, lbf.
    #[value(name = "US")]
    Us,
}

/// Significant digits of derived values in tables.
const DERIVED_DIGITS: usize = 5;

/// Run an aircraft subcommand.
pub fn run(command: Command, global: Global) -> CommandResult {
    match command {
        Command::List => list(global),
        Command::Show { aircraft, notation: None, axes: None, primed: false, units: None } => {
            show(&crate::resolve::select(&aircraft)?, global)
        }
        Command::Show { aircraft, notation, axes, primed, units } => {
            let dimensional = notation == Some(ShowNotation::Dimensional);
            if !dimensional && (axes.is_some() || primed || units.is_some()) {
                return Err(Failure::usage(
                    "--axes, --primed and --units apply to --notation dimensional only",
                ));
            }
            let notation = notation.unwrap_or(ShowNotation::Delft);
            show_in(&crate::resolve::select(&aircraft)?, notation, axes, primed, units, global)
        }
    }
}

fn list(global: Global) -> CommandResult {
    let mut out = String::new();
    let mut listed = Vec::new();
    for name in database::names() {
        let file = database::builtin_file(name).map_err(|e| anyhow::anyhow!(e))?;
        let aircraft = &file.aircraft;
        let notation = file.conversion.as_ref().map_or("delft", |c| c.notation.key());
        let mut table = Table::new([
            "condition",
            "V [m/s]",
            "m [kg]",
            "rho [kg/m^3]",
            "density from",
            "motions",
        ]);
        let mut conditions = Vec::new();
        let mut sources = Vec::new();
        for (c, record) in aircraft.conditions.iter().zip(&file.records) {
            let motions = motions(c);
            table.row([
                c.name.clone(),
                format!("{}", c.airspeed_m_s()),
                format!("{}", c.mass_kg()),
                sig(c.density_kg_m3(), DERIVED_DIGITS),
                density_from(c.density_source()),
                motions.join(", "),
            ]);
            if let Some(s) = &record.source {
                sources.push(format!("{}: {s}", c.name));
            }
            conditions.push(ListedCondition {
                name: c.name.clone(),
                address: format!("{name}:{}", c.name),
                airspeed_m_s: c.airspeed_m_s(),
                mass_kg: c.mass_kg(),
                density_kg_m3: c.density_kg_m3(),
                motions,
                source: record.source.clone(),
            });
        }
        let _ = writeln!(out, "{name}: {}", aircraft.name);
        let _ = writeln!(out, "  source: {}", aircraft.source);
        if let Some(c) = &file.conversion {
            let _ = writeln!(
                out,
                "  stored in {} notation, converted to the notes' on load",
                c.description
            );
        }
        for line in table.render().lines() {
            let _ = writeln!(out, "  {line}");
        }
        for s in sources {
            let _ = writeln!(out, "  - {s}");
        }
        out.push('\n');
        let (title, source) = (aircraft.name.clone(), aircraft.source.clone());
        listed.push(ListedAircraft { name, title, source, notation, conditions });
    }
    if global.json {
        print_json(&listed)
    } else {
        print_out(out.trim_end_matches('\n')).and_then(|()| print_out("\n"))
    }
}

/// One built-in aircraft in `aircraft list --json`.
#[derive(Serialize)]
struct ListedAircraft {
    /// The built-in name, e.g. `citation-500`.
    name: &'static str,
    /// The display name.
    title: String,
    source: String,
    /// The notation the built-in file is stored in (`delft`, `etkin`, `dimensional`); every
    /// condition is listed in the notes' notation.
    notation: &'static str,
    conditions: Vec<ListedCondition>,
}

/// One condition in `aircraft list --json`.
#[derive(Serialize)]
struct ListedCondition {
    name: String,
    /// `aircraft:condition`, as the commands take it.
    address: String,
    airspeed_m_s: f64,
    mass_kg: f64,
    density_kg_m3: f64,
    motions: Vec<&'static str>,
    /// The condition's own source, if its file gives one.
    source: Option<String>,
}

/// Print `value` as pretty JSON with the keys of every object sorted (as `serde_json`'s
/// default map orders them, which the output has always had), and a final line break.
fn print_json(value: &impl Serialize) -> CommandResult {
    let tree = serde_json::to_value(value).map_err(anyhow::Error::from)?;
    let text = serde_json::to_string_pretty(&tree).map_err(anyhow::Error::from)?;
    print_out(&format!("{text}\n"))
}

fn motions(c: &Condition) -> Vec<&'static str> {
    let mut m = Vec::new();
    if c.symmetric.is_some() {
        m.push("symmetric");
    }
    if c.asymmetric.is_some() {
        m.push("asymmetric");
    }
    m
}

fn density_from(source: DensitySource) -> String {
    match source {
        DensitySource::Given => "rho (given)".into(),
        DensitySource::Altitude(h) => format!("US-1976 at {h} m"),
        DensitySource::FromMuC => "muc: m/(muc S c)".into(),
    }
}

/// The rows of the derived-quantities table: label, value, unit.
fn derived_rows(d: &DerivedQuantities) -> [(&'static str, f64, &'static str); 8] {
    [
        ("μc = m/(ρ S c̄)", d.mu_c, "-"),
        ("μb = m/(ρ S b)", d.mu_b, "-"),
        ("CL = W/(½ρV²S)", d.lift_coefficient, "-"),
        ("weight W = m g0", d.weight_n, "N"),
        ("dynamic pressure ½ρV²", d.dynamic_pressure_pa, "Pa"),
        ("equivalent airspeed Ve = V √(ρ/ρ0)", d.equivalent_airspeed_m_s, "m/s"),
        ("symmetric time scale c̄/V", d.chord_time_s, "s"),
        ("asymmetric time scale b/V", d.span_time_s, "s"),
    ]
}

/// The numeric keys of `section` whose value `condition` has, with value and provenance.
fn values<'a>(
    section: Section,
    c: &'a Condition,
    record: Option<&'a ConditionRecord>,
) -> impl Iterator<Item = (&'static keys::Key, f64, Provenance)> + 'a {
    keys::in_section(section).filter(|k| k.kind == Kind::Number).filter_map(move |k| {
        let x = match section {
            Section::Geometry => c.geometry().value(k.name)?,
            _ => keys::condition_value(c, k.name)?,
        };
        let p = match section {
            Section::Geometry => Provenance::Given,
            _ => record.map_or(Provenance::Given, |r| r.provenance(k.name)),
        };
        // The density from an altitude or μc is derived even though `rho` is never written.
        let p = match (k.name, c.density_source()) {
            ("rho", DensitySource::Altitude(_) | DensitySource::FromMuC) => Provenance::Derived,
            ("altitude", DensitySource::Altitude(_)) => Provenance::Given,
            _ => p,
        };
        Some((k, x, p))
    })
}

fn show(selected: &Selected, global: Global) -> CommandResult {
    let c = selected.condition();
    let record = selected.record();
    if global.json {
        return print_json(&show_json(selected));
    }
    let mut out = String::new();
    let a = &selected.aircraft;
    let _ = writeln!(out, "{}: condition \"{}\" ({}:{})", a.name, c.name, selected.origin, c.name);
    let _ = writeln!(out, "source: {}", a.source);
    if let Some(s) = record.and_then(|r| r.source.as_deref()) {
        let _ = writeln!(out, "condition source: {s}");
    }
    out.push('\n');
    let _ = writeln!(out, "Geometry and flight condition");
    let mut t = Table::new(["quantity", "key", "value", "unit", "origin"]);
    for section in [Section::Geometry, Section::Condition] {
        for (k, x, p) in values(section, c, record) {
            let value = match p {
                Provenance::Derived => sig(x, DERIVED_DIGITS),
                _ => format!("{x}"),
            };
            let unit = if k.unit.is_empty() { "-" } else { k.unit };
            t.row([label(k), k.name.to_string(), value, unit.to_string(), p.as_str().into()]);
        }
    }
    out.push_str(&t.render());
    out.push('\n');
    let _ = writeln!(out, "Derived quantities (from m, rho, V and the geometry)");
    let mut t = Table::new(["quantity", "value", "unit"]);
    for (label, value, unit) in derived_rows(&c.derived_quantities()) {
        t.row([label.to_string(), sig(value, DERIVED_DIGITS), unit.to_string()]);
    }
    out.push_str(&t.render());
    if c.symmetric.is_some() {
        out.push('\n');
        let _ = writeln!(out, "Symmetric derivatives [1/rad]; rates as q c̄/V, α̇ c̄/V");
        derivative_table(
            &mut out,
            c,
            record,
            &["0", "u", "a", "adot", "q", "de"],
            &["", "û", "α", "α̇", "q", "δe"],
            &["CX", "CZ", "Cm"],
        );
    }
    if c.asymmetric.is_some() {
        out.push('\n');
        let _ = writeln!(out, "Asymmetric derivatives [1/rad]; rates as p b/2V, r b/2V, β̇ b/V");
        derivative_table(
            &mut out,
            c,
            record,
            &["b", "bdot", "p", "r", "da", "dr"],
            &["β", "β̇", "p", "r", "δa", "δr"],
            &["CY", "Cl", "Cn"],
        );
    }
    if let Some(st) = &a.statics {
        out.push('\n');
        let _ = writeln!(out, "Static-stability data [statics] (notes ch. 5, 8)");
        section_table(&mut out, st.source.as_deref(), &st.key_values(), STATICS_KEYS);
    }
    if let Some(l) = &a.lateral_controls {
        out.push('\n');
        let _ = writeln!(out, "Lateral controls [lateral_controls] (notes ch. 9)");
        section_table(&mut out, l.source.as_deref(), &l.key_values(), LATERAL_CONTROL_KEYS);
    }
    out.push('\n');
    let _ = writeln!(
        out,
        "origin: given = in the file; default = absent, zero by the format; derived = computed"
    );
    let _ = writeln!(
        out,
        "(rho from altitude or muc; muc, mub, CL as above; CX0 = CL sin θ0, CZ0 = -CL cos θ0)"
    );
    print_out(&out)
}

/// The numbers of an optional section (`[statics]`, `[lateral_controls]` and their sub-tables)
/// as a table of meaning and symbol, key, value and unit, the keys' metadata from `keys`.
fn section_table(
    out: &mut String,
    source: Option<&str>,
    values: &[(Section, &'static str, f64)],
    keys: &[keys::Key],
) {
    if let Some(source) = source {
        let _ = writeln!(out, "source: {source}");
    }
    let mut t = Table::new(["quantity", "table", "key", "value", "unit"]);
    for &(section, name, x) in values {
        let key = keys.iter().find(|k| k.section == section && k.name == name);
        let (quantity, unit) = key.map_or((name.to_string(), ""), |k| (label(k), k.unit));
        let table = section.header().trim_matches(['[', ']']);
        let unit = if unit.is_empty() { "-" } else { unit };
        t.row([quantity, table.to_string(), name.to_string(), format!("{x}"), unit.to_string()]);
    }
    out.push_str(&t.render());
}

/// A row label: meaning and symbol, e.g. "true airspeed of the steady flight V".
fn label(k: &keys::Key) -> String {
    let meaning = k.meaning.split(" (").next().unwrap_or(k.meaning);
    let meaning = meaning.split([';', ',']).next().unwrap_or(meaning);
    if k.symbol.is_empty() { meaning.to_string() } else { format!("{meaning} {}", k.symbol) }
}

/// Rows = force/moment coefficients, columns = the variables; `(default)`/`(derived)` marks
/// values the file did not give; an empty cell is a derivative the notes' model does not have.
fn derivative_table(
    out: &mut String,
    c: &Condition,
    record: Option<&ConditionRecord>,
    suffixes: &[&str],
    symbols: &[&str],
    rows: &[&str],
) {
    let mut header = vec!["coefficient".to_string()];
    header.extend(
        symbols.iter().map(|s| if s.is_empty() { "steady (0)".into() } else { s.to_string() }),
    );
    let mut t = Table::new(header);
    for row in rows {
        let mut cells = vec![row.to_string()];
        for suffix in suffixes {
            let key = format!("{row}{suffix}");
            let cell = match keys::condition_value(c, &key) {
                None => String::new(),
                Some(x) => match record.map_or(Provenance::Given, |r| r.provenance(&key)) {
                    Provenance::Given => format!("{x}"),
                    Provenance::Default => format!("{x} (default)"),
                    Provenance::Derived => format!("{} (derived)", sig(x, DERIVED_DIGITS)),
                },
            };
            cells.push(cell);
        }
        t.row(cells);
    }
    out.push_str(&t.render());
}

/// `aircraft show --json`: the file's keys, the derived quantities, provenance and units.
#[derive(Serialize)]
struct ShownCondition<'a> {
    /// The built-in name or the path, as given.
    aircraft: &'a str,
    name: &'a str,
    source: &'a str,
    geometry: BTreeMap<&'static str, f64>,
    condition: ConditionValues,
    derived: DerivedQuantities,
    /// given, default or derived, by file key.
    origin: BTreeMap<&'static str, &'static str>,
    /// The unit of each file key.
    units: BTreeMap<&'static str, &'static str>,
}

/// The condition under the file's keys, with its blocks.
#[derive(Serialize)]
struct ConditionValues {
    name: String,
    #[serde(skip_serializing_if = "Option::is_none")]
    source: Option<String>,
    #[serde(flatten)]
    values: BTreeMap<&'static str, f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    symmetric: Option<BTreeMap<&'static str, f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    asymmetric: Option<BTreeMap<&'static str, f64>>,
}

fn show_json(selected: &Selected) -> ShownCondition<'_> {
    let c = selected.condition();
    let record = selected.record();
    let mut origin = BTreeMap::new();
    let mut units = BTreeMap::new();
    let mut section_map = |section: Section| {
        let mut m = BTreeMap::new();
        for (k, x, p) in values(section, c, record) {
            m.insert(k.name, x);
            origin.insert(k.name, p.as_str());
            units.insert(k.name, if k.unit.is_empty() { "-" } else { k.unit });
        }
        m
    };
    let geometry = section_map(Section::Geometry);
    let condition = ConditionValues {
        name: c.name.clone(),
        source: record.and_then(|r| r.source.clone()),
        values: section_map(Section::Condition),
        symmetric: c.symmetric.is_some().then(|| section_map(Section::Symmetric)),
        asymmetric: c.asymmetric.is_some().then(|| section_map(Section::Asymmetric)),
    };
    ShownCondition {
        aircraft: &selected.origin,
        name: &selected.aircraft.name,
        source: &selected.aircraft.source,
        geometry,
        condition,
        derived: c.derived_quantities(),
        origin,
        units,
    }
}

/// `aircraft show --notation`: the selected condition as a file in `notation` (TOML that every
/// command reads back), or with `--json` `{"notation", "toml"}`.
fn show_in(
    selected: &Selected,
    notation: ShowNotation,
    axes: Option<ShowAxes>,
    primed: bool,
    units: Option<ShowUnits>,
    global: Global,
) -> CommandResult {
    use phugoid::aircraft::notation::{Axes, DimensionalData, EtkinData, Units, text};
    let c = selected.condition();
    let a = &selected.aircraft;
    let source = match selected.record().and_then(|r| r.source.as_deref()) {
        Some(s) => format!("{}; condition {}: {s}", a.source, c.name),
        None => format!("{}; condition {}", a.source, c.name),
    };
    let fail = |e: phugoid::aircraft::notation::NotationError| Failure::Data(anyhow::anyhow!(e));
    if notation != ShowNotation::Delft {
        let printed: Vec<_> = c
            .printed_values()
            .into_iter()
            .filter(|(k, v)| v.is_some() && matches!(*k, "muc" | "mub"))
            .map(|(k, _)| k)
            .collect();
        if !printed.is_empty() {
            eprintln!(
                "note: the printed {} of condition '{}' have no place in this notation: it gives m \
                 and rho, from which they are derived (muc = {}, mub = {})",
                printed.join(", "),
                c.name,
                sig(c.derived_quantities().mu_c, DERIVED_DIGITS),
                sig(c.derived_quantities().mu_b, DERIVED_DIGITS),
            );
        }
    }
    let (key, toml) = match notation {
        ShowNotation::Delft => {
            let one = phugoid::aircraft::Aircraft { conditions: vec![c.clone()], ..a.clone() };
            let records: Vec<_> = selected.record().cloned().into_iter().collect();
            ("delft", phugoid::aircraft::write::to_toml_with_sources(&one, &records))
        }
        ShowNotation::Etkin => {
            let e = EtkinData::from_condition(c, &a.name, &source).map_err(fail)?;
            ("etkin", text::etkin_to_toml(&e))
        }
        ShowNotation::Dimensional => {
            let axes = match axes {
                Some(ShowAxes::Body) => Axes::Body,
                _ => Axes::Stability,
            };
            let units = match units {
                Some(ShowUnits::Us) => Units::Us,
                _ => Units::Si,
            };
            let d = DimensionalData::from_condition(c, &a.name, &source, axes, primed, units)
                .map_err(fail)?;
            ("dimensional", text::dimensional_to_toml(&d))
        }
    };
    if global.json {
        #[derive(Serialize)]
        struct Shown {
            notation: &'static str,
            toml: String,
        }
        return print_json(&Shown { notation: key, toml });
    }
    print_out(&toml)
}
