//! MathML content markup of DAVE-ML `calculation`s: the expression tree as written
//! ([`Expression`]), and its compiled, allocation-free form ([`Program`]) that the model
//! evaluates.
//!
//! Values are `f64`; a relation or a logical operator gives 1 for true and 0 for false, and a
//! condition is true when its value is non-zero and not NaN. A `piecewise` takes the value of its
//! first `piece` whose condition is true, else its `otherwise`, else NaN.
//!
//! Supported operators (MathML 2 content elements, AIAA S-119-2011 §5.5): `plus`, `minus`
//! (unary or binary), `times`, `divide`, `power`, `abs`, `sin`, `cos`, `tan`, `sec`, `csc`,
//! `cot`, `arcsin`, `arccos`, `arctan`, `sinh`, `cosh`, `tanh`, `exp`, `ln`, `log` (base 10, or
//! `logbase`), `root` (square, or `degree`), `floor`, `ceiling`, `rem`, `quotient`, `max`,
//! `min`, `eq`, `neq`, `lt`, `leq`, `gt`, `geq` (chained when given more than two arguments),
//! `and`, `or`, `xor`, `not`, and DAVE-ML's `csymbol` `atan2`(y, x) (first argument the
//! numerator, as in C). Constants: `cn` (real, integer, `e-notation`, `rational`), `pi`,
//! `exponentiale`, `true`, `false`. Trigonometric arguments are in radians.

use super::error::{DaveMlError, Location};

/// A MathML operator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[allow(missing_docs)] // each variant is the MathML element of the same name
pub enum Operator {
    Plus,
    Minus,
    Times,
    Divide,
    Power,
    Abs,
    Sin,
    Cos,
    Tan,
    Sec,
    Csc,
    Cot,
    Arcsin,
    Arccos,
    Arctan,
    Sinh,
    Cosh,
    Tanh,
    Exp,
    Ln,
    /// `log`: base 10, or (with a second argument from `logbase`) that base.
    Log,
    /// `root`: square root, or (with a second argument from `degree`) that root.
    Root,
    Floor,
    Ceiling,
    Rem,
    Quotient,
    Max,
    Min,
    /// DAVE-ML's `csymbol` atan2(y, x).
    Atan2,
    Eq,
    Neq,
    Lt,
    Leq,
    Gt,
    Geq,
    And,
    Or,
    Xor,
    Not,
}

impl Operator {
    /// The operator of a MathML element name, if supported.
    pub fn from_element(name: &str) -> Option<Self> {
        use Operator::*;
        Some(match name {
            "plus" => Plus,
            "minus" => Minus,
            "times" => Times,
            "divide" => Divide,
            "power" => Power,
            "abs" => Abs,
            "sin" => Sin,
            "cos" => Cos,
            "tan" => Tan,
            "sec" => Sec,
            "csc" => Csc,
            "cot" => Cot,
            "arcsin" => Arcsin,
            "arccos" => Arccos,
            "arctan" => Arctan,
            "sinh" => Sinh,
            "cosh" => Cosh,
            "tanh" => Tanh,
            "exp" => Exp,
            "ln" => Ln,
            "log" => Log,
            "root" => Root,
            "floor" => Floor,
            "ceiling" => Ceiling,
            "rem" => Rem,
            "quotient" => Quotient,
            "max" => Max,
            "min" => Min,
            "eq" => Eq,
            "neq" => Neq,
            "lt" => Lt,
            "leq" => Leq,
            "gt" => Gt,
            "geq" => Geq,
            "and" => And,
            "or" => Or,
            "xor" => Xor,
            "not" => Not,
            _ => return None,
        })
    }

    /// The accepted argument counts: (least, most, as text).
    pub fn arity(self) -> (usize, usize, &'static str) {
        use Operator::*;
        match self {
            Plus | Times | Max | Min | And | Or | Xor => (1, usize::MAX, "at least 1"),
            Minus | Log | Root => (1, 2, "1 or 2"),
            Divide | Power | Rem | Quotient | Atan2 | Neq => (2, 2, "2"),
            Eq | Lt | Leq | Gt | Geq => (2, usize::MAX, "at least 2"),
            _ => (1, 1, "1"),
        }
    }
}

/// A MathML expression as written in the file.
#[derive(Debug, Clone, PartialEq)]
pub enum Expression {
    /// A number (`cn`, or a constant such as `pi`).
    Number(f64),
    /// A variable by `varID` (`ci`).
    Variable {
        /// The referenced `varID`.
        var_id: String,
        /// Where the `ci` is.
        location: Location,
    },
    /// An operator applied to arguments (`apply`); arity is checked when read.
    Apply {
        /// The operator.
        operator: Operator,
        /// Its arguments, in order (a `logbase` or `degree` qualifier comes last).
        arguments: Vec<Expression>,
    },
    /// A `piecewise`: (value, condition) pairs, then the optional `otherwise`.
    Piecewise {
        /// The `piece`s, each (value, condition).
        pieces: Vec<(Expression, Expression)>,
        /// The `otherwise` value.
        otherwise: Option<Box<Expression>>,
    },
}

/// Index of a node in a [`Program`].
pub(crate) type NodeId = u32;
/// Sentinel for "no otherwise".
pub(crate) const NONE: NodeId = u32::MAX;

/// One node of a [`Program`]'s arena (read by the tape builder, `super::tape`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Node {
    /// A number, in the file's units.
    Constant(f64),
    /// The variable in signal slot `.0`.
    Slot(u32),
    /// An operator on its arguments `children[start..start + len]`.
    Apply { operator: Operator, start: u32, len: u32 },
    /// (value, condition) pairs `children[start..start + 2·pieces]`, then `otherwise`
    /// ([`NONE`]: NaN).
    Piecewise { start: u32, pieces: u32, otherwise: NodeId },
}

/// `power`: an integer exponent up to 64 by repeated multiplication, else `powf`.
#[inline]
pub(crate) fn power(base: f64, exponent: f64) -> f64 {
    if exponent == exponent.trunc() && exponent.abs() <= 64.0 {
        base.powi(exponent as i32)
    } else {
        base.powf(exponent)
    }
}

/// Compiled expressions of one model: nodes in an arena, variables by slot index. Evaluating
/// allocates nothing.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Program {
    nodes: Vec<Node>,
    children: Vec<NodeId>,
}

impl Program {
    /// Compile `expression`, resolving each variable to a slot with `slot`; the slots read are
    /// pushed to `reads`. Returns the root node.
    pub(crate) fn compile(
        &mut self,
        expression: &Expression,
        slot: &mut dyn FnMut(&str, &Location) -> Result<u32, DaveMlError>,
        reads: &mut Vec<u32>,
    ) -> Result<NodeId, DaveMlError> {
        let node = match expression {
            Expression::Number(x) => Node::Constant(*x),
            Expression::Variable { var_id, location } => {
                let s = slot(var_id, location)?;
                reads.push(s);
                Node::Slot(s)
            }
            Expression::Apply { operator, arguments } => {
                let mut ids = Vec::with_capacity(arguments.len());
                for a in arguments {
                    ids.push(self.compile(a, slot, reads)?);
                }
                let start = self.children.len() as u32;
                self.children.extend_from_slice(&ids);
                Node::Apply { operator: *operator, start, len: ids.len() as u32 }
            }
            Expression::Piecewise { pieces, otherwise } => {
                let mut ids = Vec::with_capacity(2 * pieces.len());
                for (value, condition) in pieces {
                    ids.push(self.compile(value, slot, reads)?);
                    ids.push(self.compile(condition, slot, reads)?);
                }
                let otherwise = match otherwise {
                    Some(o) => self.compile(o, slot, reads)?,
                    None => NONE,
                };
                let start = self.children.len() as u32;
                self.children.extend_from_slice(&ids);
                Node::Piecewise { start, pieces: pieces.len() as u32, otherwise }
            }
        };
        self.nodes.push(node);
        let id = (self.nodes.len() - 1) as NodeId;
        // A subexpression of constants only is evaluated now (the same value it would have at
        // every evaluation: nothing here has a side effect or reads a variable).
        if !matches!(node, Node::Constant(_)) && self.is_constant(id) {
            let value = self.evaluate(id, &[]);
            self.nodes[id as usize] = Node::Constant(value);
        }
        Ok(id)
    }

    /// Node `id`.
    pub(crate) fn node(&self, id: NodeId) -> Node {
        self.nodes[id as usize]
    }

    /// The child list `start..start + len` of an apply or piecewise node.
    pub(crate) fn children(&self, start: u32, len: u32) -> &[NodeId] {
        &self.children[start as usize..(start + len) as usize]
    }

    /// Whether node `id` reads no variable (its children, all of them, are constants).
    fn is_constant(&self, id: NodeId) -> bool {
        let constant = |c: NodeId| matches!(self.nodes[c as usize], Node::Constant(_));
        match self.nodes[id as usize] {
            Node::Constant(_) => true,
            Node::Slot(_) => false,
            Node::Apply { start, len, .. } => {
                self.children[start as usize..(start + len) as usize].iter().all(|&c| constant(c))
            }
            Node::Piecewise { start, pieces, otherwise } => {
                self.children[start as usize..(start + 2 * pieces) as usize]
                    .iter()
                    .all(|&c| constant(c))
                    && (otherwise == NONE || constant(otherwise))
            }
        }
    }

    /// The value of node `id` with the variables in `slots`.
    pub(crate) fn evaluate(&self, id: NodeId, slots: &[f64]) -> f64 {
        match self.nodes[id as usize] {
            Node::Constant(x) => x,
            Node::Slot(s) => slots[s as usize],
            Node::Apply { operator, start, len } => {
                let args = &self.children[start as usize..(start + len) as usize];
                self.apply(operator, args, slots)
            }
            Node::Piecewise { start, pieces, otherwise } => {
                let pairs = &self.children[start as usize..(start + 2 * pieces) as usize];
                for pair in pairs.chunks_exact(2) {
                    if truth(self.evaluate(pair[1], slots)) {
                        return self.evaluate(pair[0], slots);
                    }
                }
                if otherwise == NONE { f64::NAN } else { self.evaluate(otherwise, slots) }
            }
        }
    }

    fn apply(&self, operator: Operator, args: &[NodeId], slots: &[f64]) -> f64 {
        use Operator::*;
        let arg = |k: usize| self.evaluate(args[k], slots);
        let all = || args.iter().map(|&a| self.evaluate(a, slots));
        let boolean = |b: bool| if b { 1.0 } else { 0.0 };
        let chain = |relation: fn(f64, f64) -> bool| {
            let mut previous = arg(0);
            for &a in &args[1..] {
                let next = self.evaluate(a, slots);
                if !relation(previous, next) {
                    return 0.0;
                }
                previous = next;
            }
            1.0
        };
        match operator {
            Plus => all().sum(),
            Times => all().product(),
            Minus if args.len() == 1 => -arg(0),
            Minus => arg(0) - arg(1),
            Divide => arg(0) / arg(1),
            Power => power(arg(0), arg(1)),
            Abs => arg(0).abs(),
            Sin => arg(0).sin(),
            Cos => arg(0).cos(),
            Tan => arg(0).tan(),
            Sec => 1.0 / arg(0).cos(),
            Csc => 1.0 / arg(0).sin(),
            Cot => 1.0 / arg(0).tan(),
            Arcsin => arg(0).asin(),
            Arccos => arg(0).acos(),
            Arctan => arg(0).atan(),
            Sinh => arg(0).sinh(),
            Cosh => arg(0).cosh(),
            Tanh => arg(0).tanh(),
            Exp => arg(0).exp(),
            Ln => arg(0).ln(),
            Log if args.len() == 1 => arg(0).log10(),
            Log => arg(0).ln() / arg(1).ln(),
            Root if args.len() == 1 => arg(0).sqrt(),
            Root => arg(0).powf(1.0 / arg(1)),
            Floor => arg(0).floor(),
            Ceiling => arg(0).ceil(),
            Rem => arg(0) % arg(1),
            Quotient => (arg(0) / arg(1)).trunc(),
            Max => all().fold(f64::NEG_INFINITY, f64::max),
            Min => all().fold(f64::INFINITY, f64::min),
            Atan2 => arg(0).atan2(arg(1)),
            Eq => chain(|a, b| a == b),
            Neq => boolean(arg(0) != arg(1)),
            Lt => chain(|a, b| a < b),
            Leq => chain(|a, b| a <= b),
            Gt => chain(|a, b| a > b),
            Geq => chain(|a, b| a >= b),
            And => boolean(all().all(truth)),
            Or => boolean(all().any(truth)),
            Xor => boolean(all().filter(|&x| truth(x)).count() % 2 == 1),
            Not => boolean(!truth(arg(0))),
        }
    }
}

/// A condition's truth: non-zero and not NaN.
#[inline]
pub(crate) fn truth(x: f64) -> bool {
    x.abs() > 0.0
}

#[cfg(test)]
pub(super) mod tests {
    use super::*;

    /// A number.
    pub(crate) fn n(x: f64) -> Expression {
        Expression::Number(x)
    }
    /// A variable by `varID`.
    pub(crate) fn v(id: &str) -> Expression {
        let location = Location { line: 1, column: 1, element: "ci".into() };
        Expression::Variable { var_id: id.into(), location }
    }
    /// An operator applied to `arguments`.
    pub(crate) fn ap(operator: Operator, arguments: Vec<Expression>) -> Expression {
        Expression::Apply { operator, arguments }
    }

    /// Evaluate with variables `x` = slot 0 and `y` = slot 1.
    fn eval(e: &Expression, x: f64, y: f64) -> f64 {
        let mut p = Program::default();
        let mut reads = Vec::new();
        let mut slot = |id: &str, _: &Location| Ok(if id == "x" { 0 } else { 1 });
        let root = p.compile(e, &mut slot, &mut reads).unwrap();
        p.evaluate(root, &[x, y])
    }

    /// A constant subexpression is folded to the value it evaluates to; one that reads a
    /// variable is not.
    #[test]
    fn constant_subexpressions_are_folded() {
        use Operator::*;
        // (2 + 3) * x: the sum is folded, the product is not.
        let mut q = Program::default();
        let mut reads = Vec::new();
        let mut slot = |_: &str, _: &Location| Ok(0);
        let e = ap(Times, vec![ap(Plus, vec![n(2.0), n(3.0)]), v("x")]);
        let root = q.compile(&e, &mut slot, &mut reads).unwrap();
        assert_eq!(q.evaluate(root, &[4.0]), 20.0);
        assert!(q.nodes.contains(&Node::Constant(5.0)), "2 + 3 folded: {:?}", q.nodes);
        let applies: Vec<_> = q
            .nodes
            .iter()
            .filter_map(
                |n| if let Node::Apply { operator, .. } = n { Some(*operator) } else { None },
            )
            .collect();
        assert_eq!(applies, [Times], "only the product is left: {:?}", q.nodes);
    }

    #[test]
    fn arithmetic_follows_mathml_semantics() {
        use Operator::*;
        assert_eq!(eval(&ap(Minus, vec![v("x")]), 3.0, 0.0), -3.0);
        assert_eq!(eval(&ap(Minus, vec![v("x"), v("y")]), 3.0, 5.0), -2.0);
        assert_eq!(eval(&ap(Plus, vec![n(1.0), v("x"), v("y")]), 2.0, 3.0), 6.0);
        assert_eq!(eval(&ap(Times, vec![n(2.0), v("x"), v("y")]), 2.0, 3.0), 12.0);
        assert_eq!(eval(&ap(Divide, vec![v("x"), v("y")]), 1.0, 4.0), 0.25);
        assert_eq!(eval(&ap(Power, vec![v("x"), n(2.0)]), -3.0, 0.0), 9.0);
        assert_eq!(eval(&ap(Power, vec![v("x"), n(0.5)]), 16.0, 0.0), 4.0);
        assert!((eval(&ap(Root, vec![v("x"), n(3.0)]), 27.0, 0.0) - 3.0).abs() < 1e-15);
        assert_eq!(eval(&ap(Log, vec![n(1000.0)]), 0.0, 0.0), 3.0);
        assert_eq!(eval(&ap(Rem, vec![n(-7.0), n(3.0)]), 0.0, 0.0), -1.0);
        assert_eq!(eval(&ap(Quotient, vec![n(-7.0), n(3.0)]), 0.0, 0.0), -2.0);
        assert_eq!(eval(&ap(Max, vec![v("x"), v("y"), n(0.0)]), -1.0, -2.0), 0.0);
        assert_eq!(eval(&ap(Min, vec![v("x"), v("y")]), -1.0, -2.0), -2.0);
        // atan2(y, x): the first argument is the numerator.
        let a = eval(&ap(Atan2, vec![v("x"), v("y")]), 1.0, -1.0);
        assert!((a - 3.0 * std::f64::consts::FRAC_PI_4).abs() < 1e-15);
    }

    #[test]
    fn relations_chain_and_piecewise_takes_the_first_true_piece() {
        use Operator::*;
        let between = ap(Lt, vec![n(0.0), v("x"), n(1.0)]);
        assert_eq!(eval(&between, 0.5, 0.0), 1.0);
        assert_eq!(eval(&between, 1.5, 0.0), 0.0);
        assert_eq!(eval(&ap(Neq, vec![v("x"), v("y")]), 1.0, 1.0), 0.0);
        assert_eq!(eval(&ap(Xor, vec![n(1.0), n(1.0), n(1.0)]), 0.0, 0.0), 1.0);
        let sign = Expression::Piecewise {
            pieces: vec![
                (n(-1.0), ap(Lt, vec![v("x"), n(0.0)])),
                (n(1.0), ap(Gt, vec![v("x"), n(0.0)])),
            ],
            otherwise: Some(Box::new(n(0.0))),
        };
        assert_eq!(eval(&sign, -2.0, 0.0), -1.0);
        assert_eq!(eval(&sign, 2.0, 0.0), 1.0);
        assert_eq!(eval(&sign, 0.0, 0.0), 0.0);
        let partial = Expression::Piecewise {
            pieces: vec![(n(1.0), ap(And, vec![ap(Gt, vec![v("x"), n(0.0)]), v("y")]))],
            otherwise: None,
        };
        assert_eq!(eval(&partial, 1.0, 1.0), 1.0);
        assert!(eval(&partial, 1.0, 0.0).is_nan(), "no true piece and no otherwise: NaN");
        // NaN is not true.
        assert!(eval(&partial, 1.0, f64::NAN).is_nan());
    }
}
