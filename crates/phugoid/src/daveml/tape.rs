//! The compiled expressions of a model as one flat instruction list (a "tape") over one
//! register file, which [`super::Model::evaluate`] runs without recursion.
//!
//! The register file is the model's [`super::Signals`]: the variables first (register i is
//! variable i), then the constants the expressions use, then one temporary per instruction.
//! Each calculation is a [`Routine`], a range of instructions whose last result is the
//! variable's value. Every operator gives the same bits as the expression tree's evaluation
//! ([`Program::evaluate`], the MathML semantics of the [`super::mathml`] module): n-ary sums
//! and products are chained from the first argument (−0 + a = a and 1·a = a exactly), `max`
//! and `min` from −∞ and +∞ as the tree's fold, relations with more than two arguments as the
//! `and` of the pairs, `and`/`or`/`xor` as their truth values combined pairwise, and a
//! `piecewise` by conditional jumps. The tests at the end check this against the tree.

use super::mathml::{NONE, Node, NodeId, Operator, Program, truth};

/// One calculation on the tape: instructions `start..end`, result in register `result`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Routine {
    start: u32,
    end: u32,
    result: u32,
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Instruction {
    Add {
        dst: u32,
        a: u32,
        b: u32,
    },
    Subtract {
        dst: u32,
        a: u32,
        b: u32,
    },
    Multiply {
        dst: u32,
        a: u32,
        b: u32,
    },
    Divide {
        dst: u32,
        a: u32,
        b: u32,
    },
    Negate {
        dst: u32,
        a: u32,
    },
    /// Any one-argument operator ([`unary`]).
    Unary {
        operator: Operator,
        dst: u32,
        a: u32,
    },
    /// Any two-argument operator ([`binary`]).
    Binary {
        operator: Operator,
        dst: u32,
        a: u32,
        b: u32,
    },
    Copy {
        dst: u32,
        a: u32,
    },
    /// Go to `target` unless register `condition` is true.
    JumpUnless {
        condition: u32,
        target: u32,
    },
    Jump {
        target: u32,
    },
}

/// The instruction list of a model, with its constants.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Tape {
    code: Vec<Instruction>,
    /// The constants, in registers `variables..variables + constants.len()`.
    constants: Vec<f64>,
    variables: u32,
    temporaries: u32,
}

/// Builds a [`Tape`] from the expression trees of a [`Program`].
pub(crate) struct TapeBuilder {
    tape: Tape,
    /// Temporaries are numbered from 0 while building and placed after the constants by
    /// [`Self::finish`]; until then a temporary register is `TEMPORARY | k`.
    constant_index: std::collections::HashMap<u64, u32>,
}

const TEMPORARY: u32 = 1 << 31;

impl TapeBuilder {
    /// A builder for a model of `variables` variables.
    pub(crate) fn new(variables: usize) -> Self {
        TapeBuilder {
            tape: Tape { variables: variables as u32, ..Tape::default() },
            constant_index: Default::default(),
        }
    }

    /// Put the expression rooted at `root` of `program` on the tape.
    pub(crate) fn routine(&mut self, program: &Program, root: NodeId) -> Routine {
        let start = self.tape.code.len() as u32;
        let result = self.emit(program, root);
        Routine { start, end: self.tape.code.len() as u32, result }
    }

    /// The finished tape, and the routines with their registers placed.
    pub(crate) fn finish(mut self, routines: &mut [&mut Routine]) -> Tape {
        let base = self.tape.variables + self.tape.constants.len() as u32;
        let place = |r: &mut u32| {
            if *r & TEMPORARY != 0 {
                *r = base + (*r & !TEMPORARY);
            }
        };
        for i in &mut self.tape.code {
            match i {
                Instruction::Add { dst, a, b }
                | Instruction::Subtract { dst, a, b }
                | Instruction::Multiply { dst, a, b }
                | Instruction::Divide { dst, a, b }
                | Instruction::Binary { dst, a, b, .. } => {
                    place(dst);
                    place(a);
                    place(b);
                }
                Instruction::Negate { dst, a }
                | Instruction::Unary { dst, a, .. }
                | Instruction::Copy { dst, a } => {
                    place(dst);
                    place(a);
                }
                Instruction::JumpUnless { condition, .. } => place(condition),
                Instruction::Jump { .. } => {}
            }
        }
        for r in routines {
            place(&mut r.result);
        }
        self.tape
    }

    fn constant(&mut self, x: f64) -> u32 {
        let next = self.tape.variables + self.tape.constants.len() as u32;
        let constants = &mut self.tape.constants;
        *self.constant_index.entry(x.to_bits()).or_insert_with(|| {
            constants.push(x);
            next
        })
    }

    fn temporary(&mut self) -> u32 {
        self.tape.temporaries += 1;
        TEMPORARY | (self.tape.temporaries - 1)
    }

    fn push(&mut self, i: Instruction) {
        self.tape.code.push(i);
    }

    /// A two-argument instruction into a new temporary.
    fn two(&mut self, operator: Operator, a: u32, b: u32) -> u32 {
        let dst = self.temporary();
        self.push(match operator {
            Operator::Plus => Instruction::Add { dst, a, b },
            Operator::Minus => Instruction::Subtract { dst, a, b },
            Operator::Times => Instruction::Multiply { dst, a, b },
            Operator::Divide => Instruction::Divide { dst, a, b },
            _ => Instruction::Binary { operator, dst, a, b },
        });
        dst
    }

    /// A one-argument instruction into a new temporary.
    fn one(&mut self, operator: Operator, a: u32) -> u32 {
        let dst = self.temporary();
        self.push(match operator {
            Operator::Minus => Instruction::Negate { dst, a },
            _ => Instruction::Unary { operator, dst, a },
        });
        dst
    }

    /// Emit node `id`; returns the register holding its value.
    fn emit(&mut self, program: &Program, id: NodeId) -> u32 {
        use Operator::*;
        match program.node(id) {
            Node::Constant(x) => self.constant(x),
            Node::Slot(s) => s,
            Node::Apply { operator, start, len } => {
                let args: Vec<u32> =
                    program.children(start, len).iter().map(|&c| self.emit(program, c)).collect();
                match (operator, &args[..]) {
                    (Plus | Times, [first, rest @ ..]) => {
                        rest.iter().fold(*first, |acc, &x| self.two(operator, acc, x))
                    }
                    (Max | Min, _) => {
                        let start = if operator == Max { f64::NEG_INFINITY } else { f64::INFINITY };
                        let start = self.constant(start);
                        args.iter().fold(start, |acc, &x| self.two(operator, acc, x))
                    }
                    (And | Or | Xor, [first, rest @ ..]) => {
                        let identity = self.constant(if operator == And { 1.0 } else { 0.0 });
                        let first = self.two(operator, *first, identity);
                        rest.iter().fold(first, |acc, &x| self.two(operator, acc, x))
                    }
                    (Eq | Lt | Leq | Gt | Geq, _) => {
                        let mut all = self.two(operator, args[0], args[1]);
                        for pair in args[1..].windows(2) {
                            let next = self.two(operator, pair[0], pair[1]);
                            all = self.two(And, all, next);
                        }
                        all
                    }
                    (_, [a]) => self.one(operator, *a),
                    (_, [a, b]) => self.two(operator, *a, *b),
                    _ => unreachable!("arity is checked when the MathML is read"),
                }
            }
            Node::Piecewise { start, pieces, otherwise } => {
                let pairs = program.children(start, 2 * pieces);
                let dst = self.temporary();
                let mut to_end = Vec::new();
                for pair in pairs.chunks_exact(2) {
                    let condition = self.emit(program, pair[1]);
                    let skip = self.tape.code.len();
                    self.push(Instruction::JumpUnless { condition, target: 0 });
                    let value = self.emit(program, pair[0]);
                    self.push(Instruction::Copy { dst, a: value });
                    to_end.push(self.tape.code.len());
                    self.push(Instruction::Jump { target: 0 });
                    let next = self.tape.code.len() as u32;
                    self.tape.code[skip] = Instruction::JumpUnless { condition, target: next };
                }
                let value = if otherwise == NONE {
                    self.constant(f64::NAN)
                } else {
                    self.emit(program, otherwise)
                };
                self.push(Instruction::Copy { dst, a: value });
                let end = self.tape.code.len() as u32;
                for k in to_end {
                    self.tape.code[k] = Instruction::Jump { target: end };
                }
                dst
            }
        }
    }
}

impl Tape {
    /// Registers a model's signals need: variables, constants, temporaries.
    pub(crate) fn registers(&self) -> usize {
        (self.variables + self.temporaries) as usize + self.constants.len()
    }

    /// Write the constants into their registers (once, when the signals are made).
    pub(crate) fn load_constants(&self, registers: &mut [f64]) {
        let base = self.variables as usize;
        registers[base..base + self.constants.len()].copy_from_slice(&self.constants);
    }

    /// Run `routine` on `registers` (the variables' current values first); returns its value.
    #[inline]
    pub(crate) fn run(&self, routine: Routine, registers: &mut [f64]) -> f64 {
        let r = registers;
        let mut pc = routine.start as usize;
        let end = routine.end as usize;
        while pc < end {
            match self.code[pc] {
                Instruction::Add { dst, a, b } => r[dst as usize] = r[a as usize] + r[b as usize],
                Instruction::Subtract { dst, a, b } => {
                    r[dst as usize] = r[a as usize] - r[b as usize]
                }
                Instruction::Multiply { dst, a, b } => {
                    r[dst as usize] = r[a as usize] * r[b as usize]
                }
                Instruction::Divide { dst, a, b } => {
                    r[dst as usize] = r[a as usize] / r[b as usize]
                }
                Instruction::Negate { dst, a } => r[dst as usize] = -r[a as usize],
                Instruction::Unary { operator, dst, a } => {
                    r[dst as usize] = unary(operator, r[a as usize])
                }
                Instruction::Binary { operator, dst, a, b } => {
                    r[dst as usize] = binary(operator, r[a as usize], r[b as usize])
                }
                Instruction::Copy { dst, a } => r[dst as usize] = r[a as usize],
                Instruction::JumpUnless { condition, target } => {
                    if !truth(r[condition as usize]) {
                        pc = target as usize;
                        continue;
                    }
                }
                Instruction::Jump { target } => {
                    pc = target as usize;
                    continue;
                }
            }
            pc += 1;
        }
        r[routine.result as usize]
    }
}

/// A one-argument operator, as the tree evaluates it.
fn unary(operator: Operator, x: f64) -> f64 {
    use Operator::*;
    match operator {
        Minus => -x,
        Abs => x.abs(),
        Sin => x.sin(),
        Cos => x.cos(),
        Tan => x.tan(),
        Sec => 1.0 / x.cos(),
        Csc => 1.0 / x.sin(),
        Cot => 1.0 / x.tan(),
        Arcsin => x.asin(),
        Arccos => x.acos(),
        Arctan => x.atan(),
        Sinh => x.sinh(),
        Cosh => x.cosh(),
        Tanh => x.tanh(),
        Exp => x.exp(),
        Ln => x.ln(),
        Log => x.log10(),
        Root => x.sqrt(),
        Floor => x.floor(),
        Ceiling => x.ceil(),
        Not => boolean(!truth(x)),
        _ => unreachable!("{operator:?} is emitted with its arguments combined pairwise"),
    }
}

/// A two-argument operator, as the tree evaluates it (`and`, `or`, `xor` on truth values,
/// `max` and `min` as one step of the tree's fold).
fn binary(operator: Operator, a: f64, b: f64) -> f64 {
    use Operator::*;
    match operator {
        Plus => a + b,
        Minus => a - b,
        Times => a * b,
        Divide => a / b,
        Power => super::mathml::power(a, b),
        Log => a.ln() / b.ln(),
        Root => a.powf(1.0 / b),
        Rem => a % b,
        Quotient => (a / b).trunc(),
        Max => a.max(b),
        Min => a.min(b),
        Atan2 => a.atan2(b),
        Eq => boolean(a == b),
        Neq => boolean(a != b),
        Lt => boolean(a < b),
        Leq => boolean(a <= b),
        Gt => boolean(a > b),
        Geq => boolean(a >= b),
        And => boolean(truth(a) && truth(b)),
        Or => boolean(truth(a) || truth(b)),
        Xor => boolean(truth(a) != truth(b)),
        _ => unreachable!("{operator:?} takes one argument"),
    }
}

fn boolean(t: bool) -> f64 {
    if t { 1.0 } else { 0.0 }
}

#[cfg(test)]
mod tests {
    use super::super::error::Location;
    use super::super::mathml::Expression;
    use super::super::mathml::tests::{ap, n, v};
    use super::*;

    /// Every operator at every arity it takes, relations chained, piecewise with and without
    /// `otherwise`, nested: the tape gives the tree's bits for x, y, z over values that include
    /// NaN, ±0 and ±∞.
    #[test]
    fn the_tape_gives_the_tree_evaluation_bit_for_bit() {
        use Operator::*;
        let (x, y, z) = (|| v("x"), || v("y"), || v("z"));
        let mut expressions = vec![];
        for op in [
            Minus, Abs, Sin, Cos, Tan, Sec, Csc, Cot, Arcsin, Arccos, Arctan, Sinh, Cosh, Tanh,
            Exp, Ln, Log, Root, Floor, Ceiling, Not, Plus, Times, Max, Min, And, Or, Xor,
        ] {
            expressions.push(ap(op, vec![x()]));
        }
        for op in [
            Plus, Minus, Times, Divide, Power, Log, Root, Rem, Quotient, Max, Min, Atan2, Eq, Neq,
            Lt, Leq, Gt, Geq, And, Or, Xor,
        ] {
            expressions.push(ap(op, vec![x(), y()]));
            expressions.push(ap(op, vec![y(), n(2.0)]));
        }
        for op in [Plus, Times, Max, Min, And, Or, Xor, Eq, Lt, Leq, Gt, Geq] {
            expressions.push(ap(op, vec![x(), y(), z()]));
            expressions.push(ap(op, vec![z(), x(), n(0.5), y()]));
        }
        expressions.push(Expression::Piecewise {
            pieces: vec![
                (ap(Times, vec![x(), y()]), ap(Lt, vec![x(), n(0.0)])),
                (ap(Sin, vec![z()]), ap(And, vec![ap(Gt, vec![y(), n(1.0)]), z()])),
            ],
            otherwise: Some(Box::new(ap(Plus, vec![x(), z()]))),
        });
        expressions.push(Expression::Piecewise {
            pieces: vec![(n(1.0), ap(Geq, vec![x(), y()]))],
            otherwise: None,
        });
        expressions.push(ap(
            Plus,
            vec![
                ap(Times, vec![n(2.0), n(3.0)]),
                Expression::Piecewise {
                    pieces: vec![(x(), y())],
                    otherwise: Some(Box::new(ap(Minus, vec![z()]))),
                },
                ap(Power, vec![x(), n(3.0)]),
            ],
        ));

        let mut program = Program::default();
        let mut reads = vec![];
        let mut slot = |id: &str, _: &Location| {
            Ok(match id {
                "x" => 0,
                "y" => 1,
                _ => 2,
            })
        };
        let roots: Vec<NodeId> = expressions
            .iter()
            .map(|e| program.compile(e, &mut slot, &mut reads).unwrap())
            .collect();
        let mut builder = TapeBuilder::new(3);
        let mut routines: Vec<Routine> =
            roots.iter().map(|&r| builder.routine(&program, r)).collect();
        let tape = builder.finish(&mut routines.iter_mut().collect::<Vec<_>>());
        let mut registers = vec![f64::NAN; tape.registers()];
        tape.load_constants(&mut registers);

        let values =
            [0.0, -0.0, 0.5, -1.25, 2.0, 3.0, 1e300, f64::INFINITY, -f64::INFINITY, f64::NAN];
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for &a in &values {
            for &b in &values {
                for &c in &[0.0, -2.0, 0.7, f64::NAN] {
                    registers[..3].copy_from_slice(&[a, b, c]);
                    for (k, (&root, &routine)) in roots.iter().zip(&routines).enumerate() {
                        let tree = program.evaluate(root, &[a, b, c]);
                        let run = tape.run(routine, &mut registers);
                        assert!(
                            same(tree, run),
                            "expression {k} at ({a}, {b}, {c}): tree {tree}, tape {run}"
                        );
                    }
                }
            }
        }
    }
}
