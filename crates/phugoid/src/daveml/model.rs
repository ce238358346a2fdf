//! A DAVE-ML model built for evaluation: variables by index, calculations compiled, tables
//! resolved, and one evaluation order (each variable after everything it reads).

use super::document::{CheckCase, Document, FunctionDef, TableSource};
use super::error::{DaveMlError, DaveMlErrorKind as Kind, Location};
use super::mathml::Program;
use super::parse::parse_document;
use super::table::{Axis, GriddedTable};
use super::tape::{Routine, Tape, TapeBuilder};
use super::units::{SiConversion, Units};
use std::collections::HashMap;

/// The index of a variable in its [`Model`] and in that model's [`Signals`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct VarIndex(u32);

impl VarIndex {
    /// The index as a `usize`, in file order of the `variableDef`s.
    pub fn get(self) -> usize {
        self.0 as usize
    }
}

/// How a variable gets its value.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    /// Set by the caller: marked `isInput` (or `isControl`, `isDisturbance`), or neither
    /// computed nor given an `initialValue`. Starts at its `initialValue`, else NaN.
    Input,
    /// Holds its `initialValue` (the caller may still overwrite it).
    Constant,
    /// Computed by its MathML `calculation`.
    Calculated,
    /// Looked up in a `function`'s table.
    Tabulated,
}

/// One variable (`variableDef`) of a model.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    var_id: String,
    name: String,
    units: Units,
    symbol: Option<String>,
    initial_value: Option<f64>,
    min_value: Option<f64>,
    max_value: Option<f64>,
    role: Role,
    is_output: bool,
    is_std_aiaa: bool,
    description: Option<String>,
    location: Location,
}

impl Variable {
    /// `varID`.
    pub fn var_id(&self) -> &str {
        &self.var_id
    }
    /// `name` (an AIAA standard name when [`Self::is_std_aiaa`]).
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The declared units; values in [`Signals`] are in these.
    pub fn units(&self) -> &Units {
        &self.units
    }
    /// `symbol`, the variable's symbol in the text (the F-16's `δe` for `elevatorDeflection`),
    /// when given.
    pub fn symbol(&self) -> Option<&str> {
        self.symbol.as_deref()
    }
    /// `initialValue`, when given.
    pub fn initial_value(&self) -> Option<f64> {
        self.initial_value
    }
    /// `minValue` and `maxValue`: the limits the value is held within, when given.
    pub fn limits(&self) -> (Option<f64>, Option<f64>) {
        (self.min_value, self.max_value)
    }
    /// How the variable gets its value.
    pub fn role(&self) -> Role {
        self.role
    }
    /// Marked `isOutput`.
    pub fn is_output(&self) -> bool {
        self.is_output
    }
    /// Marked `isStdAIAA`.
    pub fn is_std_aiaa(&self) -> bool {
        self.is_std_aiaa
    }
    /// The description, whitespace-collapsed.
    pub fn description(&self) -> Option<&str> {
        self.description.as_deref()
    }
    /// Where the `variableDef` is.
    pub fn location(&self) -> &Location {
        &self.location
    }
}

/// The values of every variable of one model, in the variables' declared units, indexed by
/// [`VarIndex`]. Made by [`Model::signals`]; [`Model::evaluate`] fills in the computed ones.
#[derive(Debug, Clone, PartialEq)]
pub struct Signals {
    /// The variables, then the registers of the model's compiled expressions (constants and
    /// temporaries).
    values: Vec<f64>,
    /// How many of `values` are variables.
    variables: usize,
}

impl Signals {
    /// The value of variable `i`, in its declared units.
    #[inline]
    pub fn get(&self, i: VarIndex) -> f64 {
        self.values[i.get()]
    }
    /// Set variable `i`, in its declared units.
    #[inline]
    pub fn set(&mut self, i: VarIndex, value: f64) {
        self.values[i.get()] = value;
    }
    /// The value of a port's variable, in SI.
    #[inline]
    pub fn get_si(&self, port: SiPort) -> f64 {
        port.conversion.to_si(self.get(port.index))
    }
    /// Set a port's variable from an SI value.
    #[inline]
    pub fn set_si(&mut self, port: SiPort, value_si: f64) {
        self.set(port.index, port.conversion.from_si(value_si));
    }
    /// All variables' values, by index.
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.variables]
    }
}

/// A variable with its conversion to SI: what a simulator binds once, then reads and writes
/// every step through [`Signals::get_si`] and [`Signals::set_si`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SiPort {
    /// The variable.
    pub index: VarIndex,
    /// Its units' conversion to SI (with the dimension, to check what it is).
    pub conversion: SiConversion,
}

#[derive(Debug, Clone, PartialEq)]
enum Compute {
    Calculate(Routine),
    Lookup(usize),
}

#[derive(Debug, Clone, PartialEq)]
struct Step {
    slot: u32,
    compute: Compute,
    low: f64,
    high: f64,
}

#[derive(Debug, Clone, PartialEq)]
struct Lookup {
    table: GriddedTable,
    inputs: Vec<u32>,
}

/// A DAVE-ML model ready to evaluate.
///
/// ```
/// use phugoid::daveml::Model;
/// let text = r#"<DAVEfunc>
///   <variableDef name="x" varID="x" units="ft"><isInput/></variableDef>
///   <variableDef name="twice" varID="y" units="ft"><isOutput/>
///     <calculation><math><apply><times/><cn>2</cn><ci>x</ci></apply></math></calculation>
///   </variableDef>
/// </DAVEfunc>"#;
/// let model = Model::parse(text, "inline.dml").unwrap();
/// let (x, y) = (model.si_port("x").unwrap(), model.si_port("y").unwrap());
/// let mut s = model.signals();
/// s.set_si(x, 0.3048); // 1 ft
/// model.evaluate(&mut s);
/// assert_eq!(s.get(y.index), 2.0); // ft
/// assert!((s.get_si(y) - 0.6096).abs() < 1e-15); // m
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    origin: String,
    name: Option<String>,
    variables: Vec<Variable>,
    by_id: HashMap<String, VarIndex>,
    by_name: HashMap<String, Option<VarIndex>>,
    inputs: Vec<VarIndex>,
    outputs: Vec<VarIndex>,
    tape: Tape,
    lookups: Vec<Lookup>,
    steps: Vec<Step>,
    input_limits: Vec<(u32, f64, f64)>,
    initial: Vec<f64>,
    check_cases: Vec<CheckCase>,
}

/// A breakpoint set's values, with the location of its `breakpointDef` (to blame).
type BreakpointSet = (Vec<f64>, Location);

/// What defines a variable.
#[derive(Clone, Copy)]
enum Source {
    Calculation,
    Function(usize),
}

impl Model {
    /// Parse and build the DAVE-ML text `text`; `origin` names it in errors (usually the path).
    pub fn parse(text: &str, origin: &str) -> Result<Self, DaveMlError> {
        Self::build(parse_document(text, origin)?, origin)
    }

    /// Build a parsed document.
    pub fn build(doc: Document, origin: &str) -> Result<Self, DaveMlError> {
        let error = |location: &Location, var: Option<&str>, kind: Kind| DaveMlError {
            origin: origin.into(),
            location: location.clone(),
            var_id: var.map(str::to_owned),
            kind,
        };
        let mut by_id: HashMap<String, VarIndex> = HashMap::new();
        let mut by_name: HashMap<String, Option<VarIndex>> = HashMap::new();
        for (i, v) in doc.variables.iter().enumerate() {
            let index = VarIndex(i as u32);
            if let Some(first) = by_id.insert(v.var_id.clone(), index) {
                let first_line = doc.variables[first.get()].location.line;
                let kind = Kind::Duplicate { what: "varID", id: v.var_id.clone(), first_line };
                return Err(error(&v.location, Some(&v.var_id), kind));
            }
            by_name.entry(v.name.clone()).and_modify(|e| *e = None).or_insert(Some(index));
            if let (Some(min), Some(max)) = (v.min_value, v.max_value)
                && min > max
            {
                return Err(error(&v.location, Some(&v.var_id), Kind::Limits { min, max }));
            }
        }
        let mut breakpoints = HashMap::new();
        for b in &doc.breakpoints {
            if let Some(first) = breakpoints.insert(b.bp_id.as_str(), b) {
                let kind = Kind::Duplicate {
                    what: "bpID",
                    id: b.bp_id.clone(),
                    first_line: first.location.line,
                };
                return Err(error(&b.location, None, kind));
            }
        }
        let mut tables = HashMap::new();
        for t in &doc.tables {
            if let Some(id) = &t.gt_id
                && let Some(first) = tables.insert(id.as_str(), t)
            {
                let kind = Kind::Duplicate {
                    what: "gtID",
                    id: id.clone(),
                    first_line: first.location.line,
                };
                return Err(error(&t.location, None, kind));
            }
        }

        // What defines each variable.
        let mut sources: Vec<Option<Source>> = doc
            .variables
            .iter()
            .map(|v| v.calculation.as_ref().map(|_| Source::Calculation))
            .collect();
        let describe = |s: Source| match s {
            Source::Calculation => "its calculation".to_owned(),
            Source::Function(f) => format!("function `{}`", doc.functions[f].name),
        };
        for (fi, f) in doc.functions.iter().enumerate() {
            let Some(&out) = by_id.get(&f.output) else {
                let kind = Kind::Unknown { what: "varID", id: f.output.clone() };
                return Err(error(&f.location, Some(&f.output), kind));
            };
            if let Some(first) = sources[out.get()] {
                let kind = Kind::DefinedTwice {
                    first: describe(first),
                    second: describe(Source::Function(fi)),
                };
                return Err(error(&f.location, Some(&f.output), kind));
            }
            sources[out.get()] = Some(Source::Function(fi));
        }

        // Compile every definition and note what each reads.
        let mut program = Program::default();
        let mut lookups = Vec::new();
        let mut computed: Vec<Option<(Compute, Vec<u32>)>> = vec![None; doc.variables.len()];
        let mut tape = TapeBuilder::new(doc.variables.len());
        for (i, v) in doc.variables.iter().enumerate() {
            let own = Some(v.var_id.as_str());
            match sources[i] {
                None => {}
                Some(Source::Calculation) => {
                    let Some(expression) = &v.calculation else { continue };
                    let mut reads = Vec::new();
                    let mut slot = |id: &str, at: &Location| {
                        by_id.get(id).map(|x| x.0).ok_or_else(|| {
                            error(at, own, Kind::Unknown { what: "varID", id: id.to_owned() })
                        })
                    };
                    let root = program.compile(expression, &mut slot, &mut reads)?;
                    computed[i] = Some((Compute::Calculate(tape.routine(&program, root)), reads));
                }
                Some(Source::Function(fi)) => {
                    let f = &doc.functions[fi];
                    let lookup = Self::lookup(&doc, f, &by_id, &breakpoints, &tables, &error)?;
                    let reads = lookup.inputs.clone();
                    lookups.push(lookup);
                    computed[i] = Some((Compute::Lookup(lookups.len() - 1), reads));
                }
            }
        }

        let mut routines: Vec<&mut Routine> = computed
            .iter_mut()
            .filter_map(|c| match c {
                Some((Compute::Calculate(r), _)) => Some(r),
                _ => None,
            })
            .collect();
        let tape = tape.finish(&mut routines);

        let order = evaluation_order(&computed).map_err(|cycle| {
            let names: Vec<&str> =
                cycle.iter().map(|&i| doc.variables[i].var_id.as_str()).collect();
            let first = &doc.variables[cycle[0]];
            let kind = Kind::Cycle { cycle: format!("{} -> {}", names.join(" -> "), names[0]) };
            error(&first.location, Some(&first.var_id), kind)
        })?;

        let limit = |v: &super::document::VariableDef| {
            (v.min_value.unwrap_or(f64::NEG_INFINITY), v.max_value.unwrap_or(f64::INFINITY))
        };
        let mut steps = Vec::with_capacity(order.len());
        for i in order {
            let Some((compute, _)) = computed[i].take() else { continue };
            let (low, high) = limit(&doc.variables[i]);
            steps.push(Step { slot: i as u32, compute, low, high });
        }

        let mut variables = Vec::with_capacity(doc.variables.len());
        let (mut inputs, mut outputs, mut initial, mut input_limits) =
            (vec![], vec![], vec![], vec![]);
        for (i, v) in doc.variables.into_iter().enumerate() {
            let role = match sources[i] {
                Some(Source::Calculation) => Role::Calculated,
                Some(Source::Function(_)) => Role::Tabulated,
                None if v.is_input || v.initial_value.is_none() => Role::Input,
                None => Role::Constant,
            };
            let (low, high) = limit(&v);
            if matches!(role, Role::Input | Role::Constant) {
                if low > f64::NEG_INFINITY || high < f64::INFINITY {
                    input_limits.push((i as u32, low, high));
                }
                initial.push(clamp(v.initial_value.unwrap_or(f64::NAN), low, high));
            } else {
                initial.push(f64::NAN);
            }
            if role == Role::Input {
                inputs.push(VarIndex(i as u32));
            }
            if v.is_output {
                outputs.push(VarIndex(i as u32));
            }
            variables.push(Variable {
                var_id: v.var_id,
                name: v.name,
                units: v.units,
                symbol: v.symbol,
                initial_value: v.initial_value,
                min_value: v.min_value,
                max_value: v.max_value,
                role,
                is_output: v.is_output,
                is_std_aiaa: v.is_std_aiaa,
                description: v.description,
                location: v.location,
            });
        }
        let model = Self {
            origin: origin.to_owned(),
            name: doc.name,
            variables,
            by_id,
            by_name,
            inputs,
            outputs,
            tape,
            lookups,
            steps,
            input_limits,
            initial,
            check_cases: doc.check_cases,
        };
        Ok(model)
    }

    fn lookup(
        doc: &Document,
        f: &FunctionDef,
        by_id: &HashMap<String, VarIndex>,
        breakpoints: &HashMap<&str, &super::document::BreakpointDef>,
        tables: &HashMap<&str, &super::document::GriddedTableDef>,
        error: &dyn Fn(&Location, Option<&str>, Kind) -> DaveMlError,
    ) -> Result<Lookup, DaveMlError> {
        let own = Some(f.output.as_str());
        // The breakpoint sets and values, with the place to blame for each.
        let (sets, data, at): (Vec<BreakpointSet>, Vec<f64>, Location) = match &f.table {
            TableSource::Reference(id, at) => {
                let t = tables.get(id.as_str()).ok_or_else(|| {
                    error(at, own, Kind::Unknown { what: "gtID", id: id.clone() })
                })?;
                (Self::sets(t, breakpoints, own, error)?, t.data.clone(), t.location.clone())
            }
            TableSource::Inline(k) => {
                let t = &doc.tables[*k];
                (Self::sets(t, breakpoints, own, error)?, t.data.clone(), t.location.clone())
            }
            TableSource::Points { breakpoints, data } => {
                let sets =
                    breakpoints.iter().zip(&f.inputs).map(|(b, r)| (b.clone(), r.location.clone()));
                (sets.collect(), data.clone(), f.location.clone())
            }
        };
        if sets.len() != f.inputs.len() {
            let kind = Kind::Dimensions { variables: f.inputs.len(), breakpoints: sets.len() };
            return Err(error(&f.location, own, kind));
        }
        let mut axes = Vec::with_capacity(sets.len());
        let mut inputs = Vec::with_capacity(sets.len());
        for ((values, bp_at), r) in sets.into_iter().zip(&f.inputs) {
            let slot = by_id.get(&r.var_id).ok_or_else(|| {
                error(&r.location, own, Kind::Unknown { what: "varID", id: r.var_id.clone() })
            })?;
            inputs.push(slot.0);
            let axis =
                Axis::new(values, r.min, r.max, r.extrapolate, r.interpolate).map_err(|kind| {
                    let place =
                        if matches!(kind, Kind::Limits { .. }) { &r.location } else { &bp_at };
                    error(place, own, kind)
                })?;
            axes.push(axis);
        }
        let table = GriddedTable::new(axes, data).map_err(|kind| error(&at, own, kind))?;
        Ok(Lookup { table, inputs })
    }

    /// A table's breakpoint sets, each with the location of its `breakpointDef`.
    fn sets(
        t: &super::document::GriddedTableDef,
        breakpoints: &HashMap<&str, &super::document::BreakpointDef>,
        own: Option<&str>,
        error: &dyn Fn(&Location, Option<&str>, Kind) -> DaveMlError,
    ) -> Result<Vec<BreakpointSet>, DaveMlError> {
        t.breakpoints
            .iter()
            .map(|(id, at)| {
                let b = breakpoints.get(id.as_str()).ok_or_else(|| {
                    error(at, own, Kind::Unknown { what: "bpID", id: id.clone() })
                })?;
                Ok((b.values.clone(), b.location.clone()))
            })
            .collect()
    }

    /// The origin given to [`Self::parse`] (usually the file path).
    pub fn origin(&self) -> &str {
        &self.origin
    }

    /// The `fileHeader` name, when given.
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }

    /// Every variable, in file order ([`VarIndex`] order).
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// The variable at `i`.
    pub fn variable(&self, i: VarIndex) -> &Variable {
        &self.variables[i.get()]
    }

    /// The variable with `varID` = `var_id`.
    pub fn index_of(&self, var_id: &str) -> Option<VarIndex> {
        self.by_id.get(var_id).copied()
    }

    /// The variable with `name` = `name`, when exactly one has it.
    pub fn index_of_name(&self, name: &str) -> Option<VarIndex> {
        self.by_name.get(name).copied().flatten()
    }

    /// The variables the caller sets ([`Role::Input`]), in file order.
    pub fn inputs(&self) -> &[VarIndex] {
        &self.inputs
    }

    /// The variables marked `isOutput`, in file order.
    pub fn outputs(&self) -> &[VarIndex] {
        &self.outputs
    }

    /// The `staticShot` check cases of the file's `checkData`.
    pub fn check_cases(&self) -> &[CheckCase] {
        &self.check_cases
    }

    /// The variable `var_id` with its SI conversion, for a caller working in SI.
    pub fn si_port(&self, var_id: &str) -> Result<SiPort, DaveMlError> {
        let index = self.index_of(var_id).ok_or_else(|| DaveMlError {
            origin: self.origin.as_str().into(),
            location: Location { line: 1, column: 1, element: "DAVEfunc".into() },
            var_id: Some(var_id.to_owned()),
            kind: Kind::Unknown { what: "varID", id: var_id.to_owned() },
        })?;
        let v = self.variable(index);
        let conversion = v.units.si().ok_or_else(|| DaveMlError {
            origin: self.origin.as_str().into(),
            location: v.location.clone(),
            var_id: Some(var_id.to_owned()),
            kind: Kind::UnknownUnits { units: v.units.text().to_owned() },
        })?;
        Ok(SiPort { index, conversion })
    }

    /// Fresh signals: inputs and constants at their initial values (inputs without one at
    /// NaN, so that an input left unset shows in every value it reaches), all within their
    /// limits; computed variables NaN until [`Self::evaluate`].
    pub fn signals(&self) -> Signals {
        let mut values = self.initial.clone();
        values.resize(self.tape.registers(), f64::NAN);
        self.tape.load_constants(&mut values);
        Signals { values, variables: self.variables.len() }
    }

    /// Compute every calculated and tabulated variable from the inputs and constants in
    /// `signals`, in dependency order; first hold each input and constant within its limits.
    /// Allocates nothing.
    ///
    /// # Panics
    /// If `signals` was made by another model with a different number of variables.
    #[track_caller]
    pub fn evaluate(&self, signals: &mut Signals) {
        let s = &mut signals.values;
        assert_eq!(s.len(), self.tape.registers(), "signals of another model");
        for &(slot, low, high) in &self.input_limits {
            s[slot as usize] = clamp(s[slot as usize], low, high);
        }
        for step in &self.steps {
            let value = match step.compute {
                Compute::Calculate(routine) => self.tape.run(routine, s),
                Compute::Lookup(k) => {
                    let l = &self.lookups[k];
                    l.table.lookup(|d| s[l.inputs[d] as usize])
                }
            };
            s[step.slot as usize] = clamp(value, step.low, step.high);
        }
    }
}

/// `x` held within `[low, high]`; NaN stays NaN.
#[inline]
fn clamp(x: f64, low: f64, high: f64) -> f64 {
    if x < low {
        low
    } else if x > high {
        high
    } else {
        x
    }
}

/// An order of the computed variables in which each comes after the computed variables it
/// reads (depth-first, in file order), or the variables of a cycle.
fn evaluation_order(computed: &[Option<(Compute, Vec<u32>)>]) -> Result<Vec<usize>, Vec<usize>> {
    #[derive(Clone, Copy, PartialEq)]
    enum Mark {
        New,
        Open,
        Done,
    }
    let mut mark = vec![Mark::New; computed.len()];
    let mut order = Vec::new();
    for start in 0..computed.len() {
        if mark[start] != Mark::New || computed[start].is_none() {
            continue;
        }
        // Iterative depth-first search: (variable, next dependency to visit).
        let mut stack = vec![(start, 0usize)];
        mark[start] = Mark::Open;
        while let Some(&mut (v, ref mut next)) = stack.last_mut() {
            let reads = computed[v].as_ref().map_or(&[][..], |(_, r)| r.as_slice());
            if let Some(&dep) = reads.get(*next) {
                *next += 1;
                let dep = dep as usize;
                if computed[dep].is_none() {
                    continue;
                }
                match mark[dep] {
                    Mark::Done => {}
                    Mark::Open => {
                        let from = stack.iter().position(|&(u, _)| u == dep).unwrap_or(0);
                        return Err(stack[from..].iter().map(|&(u, _)| u).collect());
                    }
                    Mark::New => {
                        mark[dep] = Mark::Open;
                        stack.push((dep, 0));
                    }
                }
            } else {
                mark[v] = Mark::Done;
                order.push(v);
                stack.pop();
            }
        }
    }
    Ok(order)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(body: &str) -> Result<Model, DaveMlError> {
        Model::parse(&format!("<DAVEfunc>\n{body}\n</DAVEfunc>"), "t.dml")
    }

    fn var(id: &str, extra: &str, inner: &str) -> String {
        format!(
            "<variableDef name=\"{id}\" varID=\"{id}\" units=\"nd\" {extra}>{inner}</variableDef>\n"
        )
    }

    fn calc(math: &str) -> String {
        format!("<calculation><math>{math}</math></calculation>")
    }

    #[test]
    fn variables_are_evaluated_after_what_they_read_whatever_the_file_order() {
        // z = y + 1 is defined before y = 2 x, which reads the input x.
        let body = var("z", "", &calc("<apply><plus/><ci>y</ci><cn>1</cn></apply>"))
            + &var("y", "", &calc("<apply><times/><cn>2</cn><ci>x</ci></apply>"))
            + &var("x", "", "<isInput/>");
        let m = model(&body).unwrap();
        let (x, z) = (m.index_of("x").unwrap(), m.index_of("z").unwrap());
        assert_eq!(m.inputs(), &[x]);
        let mut s = m.signals();
        assert!(s.get(x).is_nan(), "an input without initialValue starts as NaN");
        s.set(x, 3.0);
        m.evaluate(&mut s);
        assert_eq!(s.get(z), 7.0);
    }

    #[test]
    fn limits_hold_inputs_and_computed_values() {
        let body = var("x", "initialValue=\"5\" maxValue=\"2\"", "<isInput/>")
            + &var("y", "minValue=\"-1\"", &calc("<apply><minus/><ci>x</ci></apply>"));
        let m = model(&body).unwrap();
        let (x, y) = (m.index_of("x").unwrap(), m.index_of("y").unwrap());
        let mut s = m.signals();
        assert_eq!(s.get(x), 2.0);
        m.evaluate(&mut s);
        assert_eq!(s.get(y), -1.0);
        s.set(x, 0.5);
        m.evaluate(&mut s);
        assert_eq!(s.get(y), -0.5);
    }

    #[test]
    fn a_cycle_is_an_error_naming_its_variables() {
        let body = var("a", "", &calc("<ci>b</ci>")) + &var("b", "", &calc("<ci>a</ci>"));
        let e = model(&body).unwrap_err();
        assert_eq!(e.kind, Kind::Cycle { cycle: "a -> b -> a".into() });
        assert_eq!((e.location.line, &*e.location.element), (2, "variableDef"));
        assert_eq!(e.var_id.as_deref(), Some("a"));
    }

    #[test]
    fn references_to_unknown_or_duplicate_identifiers_are_located() {
        let e = model(&var("a", "", &calc("<ci>nope</ci>"))).unwrap_err();
        assert_eq!(e.kind, Kind::Unknown { what: "varID", id: "nope".into() });
        assert_eq!((e.location.line, &*e.location.element), (2, "ci"));
        assert_eq!(e.to_string(), "t.dml:2:64: <ci> varID `a`: unknown varID `nope`");

        let e = model(&(var("a", "", "") + &var("a", "", ""))).unwrap_err();
        assert_eq!(e.kind, Kind::Duplicate { what: "varID", id: "a".into(), first_line: 2 });
        assert_eq!(e.location.line, 3);

        let f = "<function name=\"f\"><independentVarRef varID=\"x\"/><dependentVarRef varID=\"y\"/>\
                 <functionDefn><griddedTableRef gtID=\"missing\"/></functionDefn></function>";
        let e = model(&(var("x", "", "<isInput/>") + &var("y", "", "") + f)).unwrap_err();
        assert_eq!(e.kind, Kind::Unknown { what: "gtID", id: "missing".into() });
        assert_eq!((&*e.location.element, e.var_id.as_deref()), ("griddedTableRef", Some("y")));
    }

    #[test]
    fn a_function_looks_up_its_table_and_a_second_definition_is_refused() {
        let table = "<breakpointDef bpID=\"X\" units=\"nd\"><bpVals>0, 1, 2</bpVals></breakpointDef>\
                     <griddedTableDef gtID=\"T\"><breakpointRefs><bpRef bpID=\"X\"/></breakpointRefs>\
                     <dataTable>10 20 40</dataTable></griddedTableDef>";
        let f = "<function name=\"f\"><independentVarRef varID=\"x\" extrapolate=\"max\"/>\
                 <dependentVarRef varID=\"y\"/><functionDefn><griddedTableRef gtID=\"T\"/></functionDefn></function>";
        let base = var("x", "", "<isInput/>") + &var("y", "", "") + table + f;
        let m = model(&base).unwrap();
        let (x, y) = (m.index_of("x").unwrap(), m.index_of("y").unwrap());
        assert_eq!(m.variable(y).role(), Role::Tabulated);
        let mut s = m.signals();
        for (input, want) in [(0.5, 15.0), (1.5, 30.0), (-1.0, 10.0), (3.0, 60.0)] {
            s.set(x, input);
            m.evaluate(&mut s);
            assert_eq!(s.get(y), want, "x = {input}");
        }
        let twice = base.replace(&var("y", "", ""), &var("y", "", &calc("<cn>1</cn>")));
        let e = model(&twice).unwrap_err();
        assert!(matches!(e.kind, Kind::DefinedTwice { .. }), "{e}");
    }

    #[test]
    fn si_ports_convert_and_refuse_units_without_a_conversion() {
        let body = "<variableDef name=\"a\" varID=\"a\" units=\"deg\"><isInput/></variableDef>\
                    <variableDef name=\"b\" varID=\"b\" units=\"nim_h\"><isInput/></variableDef>";
        let m = model(body).unwrap();
        let a = m.si_port("a").unwrap();
        let mut s = m.signals();
        s.set_si(a, std::f64::consts::PI);
        assert!((s.get(a.index) - 180.0).abs() < 1e-12);
        assert_eq!(m.si_port("b").unwrap_err().kind, Kind::UnknownUnits { units: "nim_h".into() });
        assert!(matches!(m.si_port("c").unwrap_err().kind, Kind::Unknown { .. }));
    }
}
