//! The expression language of matrix entries, load vectors and outputs.
//!
//! A recursive-descent parser (precedence climbing) over the grammar
//!
//! ```text
//! expr   := term (("+" | "-") term)*
//! term   := unary (("*" | "/") unary)*
//! unary  := ("+" | "-") unary | power
//! power  := atom ("^" integer)?
//! atom   := number | symbol | "(" expr ")"
//! ```
//!
//! so `-x^2` is `-(x^2)` and `9/10*q` is `(9/10)·q`. Numbers are exact
//! (`0.4` = 2/5, `1e-3` = 1/1000); powers are non-negative integer literals;
//! division is by non-zero constants, keeping every value a polynomial, except
//! in [`parse_fraction`] (matrix entries and load vectors), which also divides
//! by any non-zero expression free of the model variable and returns N/D.
//! Errors carry the byte span inside the expression.

use std::ops::Range;

use num_traits::{ToPrimitive, Zero};
use thiserror::Error;

use crate::domain::{Q, RationalError, parse_rational};
use crate::poly::{MPoly, reduce_fraction};

/// A value while parsing: numerator and denominator (the denominator is 1
/// unless fractions are allowed).
type Frac = (MPoly, MPoly);

fn one() -> MPoly {
    MPoly::constant(Q::from_integer(1.into()))
}

/// Names people write for the model variable; used in a model that calls
/// it something else, the error names the model's variable.
const VARIABLE_SPELLINGS: &[&str] = &["qbar", "q_bar", "qb", "q", "Q", "lambda", "λ", "x"];

/// The digits of π used for the constant `pi` (error below 10⁻²⁰).
pub const PI_DIGITS: &str = "3.14159265358979323846";

/// Whether `name` is the constant π (`pi` or `π`) when no model name shadows it.
pub fn is_pi(name: &str) -> bool {
    name == "pi" || name == "π"
}

/// π as the exact rational 314159265358979323846/10²⁰, within 10⁻²⁰ of π.
pub fn pi() -> Q {
    parse_rational(PI_DIGITS).expect("a decimal")
}

/// Whether the expression uses the constant π (an identifier `pi` or `π` that
/// `scope` does not bind), so that the report can state its rational value.
pub fn uses_pi(src: &str, scope: &dyn Scope) -> bool {
    tokenize(src).is_ok_and(|toks| {
        toks.iter()
            .any(|(t, _)| matches!(t, Tok::Ident(n) if is_pi(n) && scope.resolve(n).is_none()))
    })
}

/// Largest exponent accepted after `^`.
pub const MAX_EXPONENT: u32 = 1000;
/// Longest expression accepted, in bytes.
pub const MAX_EXPRESSION_LEN: usize = 100_000;
/// Largest total degree of an entry (or of any intermediate product).
pub const MAX_DEGREE: u32 = 1000;
/// Deepest nesting of parentheses and signs (the parser is recursive).
pub const MAX_NESTING: usize = 200;
/// Largest size, in bits, of a coefficient's numerator or denominator.
pub const MAX_COEFFICIENT_BITS: u64 = 100_000;
/// Largest number of term-by-term products in one expression, summed over
/// its multiplications and powers (bounds the work an expression can ask).
pub const MAX_TERM_PRODUCT: usize = 2_000_000;

/// What a name stands for while parsing.
#[derive(Clone, Debug, PartialEq)]
pub enum Binding {
    /// A polynomial variable with this index.
    Var(usize),
    /// A fixed exact value (a bound parameter).
    Value(Q),
    /// A known name that may not appear here (with the reason shown to the user).
    Forbidden(String),
}

/// Resolves symbol names; the model builds one per context (matrix entry,
/// load vector, output).
pub trait Scope {
    /// What `name` means here, or `None` if it is unknown.
    fn resolve(&self, name: &str) -> Option<Binding>;
    /// All names that would resolve, for "did you mean" hints.
    fn known_names(&self) -> Vec<String>;
}

/// Why an expression was rejected.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum ExprErrorKind {
    /// Nothing to parse.
    #[error("the expression is empty")]
    Empty,
    /// The expression exceeds [`MAX_EXPRESSION_LEN`].
    #[error("the expression is longer than {MAX_EXPRESSION_LEN} bytes")]
    TooLong,
    /// A character outside the language.
    #[error("unexpected character `{0}`")]
    UnexpectedChar(char),
    /// The text ended where more was needed.
    #[error("unexpected end of expression: expected {0}")]
    UnexpectedEnd(&'static str),
    /// A token in the wrong place.
    #[error("unexpected `{found}`: expected {expected}")]
    UnexpectedToken {
        /// The token found.
        found: String,
        /// What would have been valid.
        expected: &'static str,
    },
    /// Two operands side by side, e.g. `2qbar`.
    #[error("missing operator before `{0}` (write `*` for a product)")]
    MissingOperator(String),
    /// An unclosed or stray parenthesis.
    #[error("unbalanced parenthesis")]
    Unbalanced,
    /// A number that could not be read.
    #[error("{0}")]
    Number(RationalError),
    /// A name that is not a dof, parameter, free symbol or the variable.
    #[error("unknown symbol `{name}`{}", .suggestion.as_ref().map(|s| format!(" (did you mean `{s}`?)")).unwrap_or_default())]
    UnknownSymbol {
        /// The name as written.
        name: String,
        /// The closest known name, if any is close.
        suggestion: Option<String>,
    },
    /// A usual name of the dynamic-pressure variable, in a model whose
    /// variable is named otherwise (`variable = "q"`, entry `1 - qbar`).
    #[error(
        "unknown symbol `{name}`: this model's variable is named `{variable}` (set by `variable = ...`); write `{variable}`"
    )]
    NotTheVariable {
        /// The name as written.
        name: String,
        /// The model's variable.
        variable: String,
    },
    /// `NaN`, `inf`, `infinity` written as a word: not a number the model can hold.
    #[error("`{0}` is not a finite number (model entries are exact rationals)")]
    NotFinite(String),
    /// A known name used where it is not allowed.
    #[error("`{name}` cannot appear here: {reason}")]
    Forbidden {
        /// The name.
        name: String,
        /// Why.
        reason: String,
    },
    /// A function call; the language has none (yet).
    #[error("unknown function `{0}`")]
    UnknownFunction(String),
    /// `x^-1`.
    #[error("negative powers are not allowed (the entries must be polynomials)")]
    NegativePower,
    /// `x^0.5` or `x^k`.
    #[error("a power must be a non-negative integer literal")]
    NonIntegerPower,
    /// `x^100000`.
    #[error("the power {0} exceeds the limit {MAX_EXPONENT}")]
    PowerTooLarge(String),
    /// Division by something that is not a constant, where only numbers may divide.
    #[error(
        "division by `{0}`, which is not a constant (division by free symbols and parameters is allowed in matrix entries and `rhs` only)"
    )]
    DivisionBySymbol(String),
    /// Division by an expression containing the model variable.
    #[error(
        "division by `{divisor}`, which contains the variable `{variable}` (a denominator may contain free symbols and parameters, never the variable: the entries must stay polynomial in `{variable}`)"
    )]
    DivisionByVariable {
        /// The divisor as written.
        divisor: String,
        /// The model's variable.
        variable: String,
    },
    /// Division by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// A product or power of total degree above [`MAX_DEGREE`].
    #[error("the degree of this product exceeds the limit {MAX_DEGREE}")]
    DegreeTooLarge,
    /// A coefficient larger than [`MAX_COEFFICIENT_BITS`].
    #[error("a coefficient of this product would exceed {MAX_COEFFICIENT_BITS} bits")]
    CoefficientTooLarge,
    /// Products with too many terms ([`MAX_TERM_PRODUCT`]).
    #[error("the products in this expression are too large (more than {MAX_TERM_PRODUCT} term products)")]
    TooManyTerms,
    /// Parentheses or signs nested deeper than [`MAX_NESTING`].
    #[error("parentheses or signs are nested more than {MAX_NESTING} deep")]
    TooDeep,
}

/// The largest numerator or denominator size in bits among the coefficients.
fn coefficient_bits(p: &MPoly) -> u64 {
    p.terms()
        .map(|(_, c)| c.numer().bits().max(c.denom().bits()))
        .max()
        .unwrap_or(0)
}

/// `a·b`, refused before any work when it would break a limit; `work` counts
/// the term products spent so far in the expression.
fn checked_mul(a: &MPoly, b: &MPoly, work: &mut usize) -> Result<MPoly, ExprErrorKind> {
    if a.total_degree() as u64 + b.total_degree() as u64 > MAX_DEGREE as u64 {
        return Err(ExprErrorKind::DegreeTooLarge);
    }
    if coefficient_bits(a) + coefficient_bits(b) > MAX_COEFFICIENT_BITS {
        return Err(ExprErrorKind::CoefficientTooLarge);
    }
    *work = work.saturating_add(a.len().saturating_mul(b.len()));
    if *work > MAX_TERM_PRODUCT {
        return Err(ExprErrorKind::TooManyTerms);
    }
    Ok(a.mul(b))
}

/// `base^e` by repeated squaring, every step through [`checked_mul`].
fn checked_pow(base: &MPoly, mut e: u32, work: &mut usize) -> Result<MPoly, ExprErrorKind> {
    let mut acc = MPoly::constant(Q::from_integer(1.into()));
    let mut sq = base.clone();
    loop {
        if e & 1 == 1 {
            acc = checked_mul(&acc, &sq, work)?;
        }
        e >>= 1;
        if e == 0 {
            return Ok(acc);
        }
        sq = checked_mul(&sq, &sq, work)?;
    }
}

/// An expression error and where it is (byte range within the expression).
#[derive(Debug, Clone, PartialEq, Error)]
#[error("{kind} (at column {})", .span.start + 1)]
pub struct ExprError {
    /// What is wrong.
    pub kind: ExprErrorKind,
    /// Where, as a byte range of the expression text.
    pub span: Range<usize>,
}

#[derive(Clone, Debug, PartialEq)]
enum Tok {
    Num(String),
    Ident(String),
    Op(char),
    LParen,
    RParen,
}

fn tokenize(src: &str) -> Result<Vec<(Tok, Range<usize>)>, ExprError> {
    let bytes = src.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        if c.is_ascii_digit() || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            while i < bytes.len() && (bytes[i].is_ascii_digit() || bytes[i] == b'.' || bytes[i] == b'_') {
                i += 1;
            }
            if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
                let mut j = i + 1;
                if j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-') {
                    j += 1;
                }
                if j < bytes.len() && bytes[j].is_ascii_digit() {
                    i = j;
                    while i < bytes.len() && bytes[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            out.push((Tok::Num(src[start..i].to_string()), start..i));
            continue;
        }
        let first = src[start..].chars().next().unwrap_or('?');
        if first.is_alphabetic() || first == '_' {
            // Identifiers are Unicode letters, digits and `_` (θ1, α_0, π).
            i = src[start..]
                .char_indices()
                .find(|&(_, ch)| !(ch.is_alphanumeric() || ch == '_'))
                .map_or(src.len(), |(off, _)| start + off);
            out.push((Tok::Ident(src[start..i].to_string()), start..i));
            continue;
        }
        let tok = match c {
            b'+' | b'-' | b'*' | b'/' | b'^' => Tok::Op(c as char),
            b'(' => Tok::LParen,
            b')' => Tok::RParen,
            _ => {
                let ch = src[start..].chars().next().unwrap_or('?');
                return Err(ExprError {
                    kind: ExprErrorKind::UnexpectedChar(ch),
                    span: start..start + ch.len_utf8(),
                });
            }
        };
        i += 1;
        out.push((tok, start..i));
    }
    Ok(out)
}

struct Parser<'a> {
    src: &'a str,
    toks: Vec<(Tok, Range<usize>)>,
    pos: usize,
    scope: &'a dyn Scope,
    depth: usize,
    work: usize,
    /// Whether division by a non-constant (variable-free) expression is allowed.
    fractions: bool,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos).map(|t| &t.0)
    }

    fn span(&self) -> Range<usize> {
        self.toks
            .get(self.pos)
            .map(|t| t.1.clone())
            .unwrap_or(self.src.len()..self.src.len())
    }

    fn err<T>(&self, kind: ExprErrorKind, span: Range<usize>) -> Result<T, ExprError> {
        Err(ExprError { kind, span })
    }

    fn expr(&mut self) -> Result<Frac, ExprError> {
        let mut acc = self.term()?;
        while let Some(Tok::Op(op @ ('+' | '-'))) = self.peek() {
            let op = *op;
            self.pos += 1;
            let start = self.span().start;
            let rhs = self.term()?;
            let end = self.toks.get(self.pos - 1).map_or(start, |t| t.1.end);
            let rhs = if op == '+' { rhs } else { (rhs.0.neg(), rhs.1) };
            acc = if acc.1 == rhs.1 {
                (acc.0.add(&rhs.0), acc.1)
            } else {
                let at = |kind| ExprError { kind, span: start..end };
                let a = checked_mul(&acc.0, &rhs.1, &mut self.work).map_err(at)?;
                let b = checked_mul(&rhs.0, &acc.1, &mut self.work).map_err(at)?;
                let d = checked_mul(&acc.1, &rhs.1, &mut self.work).map_err(at)?;
                reduce_fraction(&a.add(&b), &d).expect("a product of non-zero denominators")
            };
        }
        Ok(acc)
    }

    fn term(&mut self) -> Result<Frac, ExprError> {
        let mut acc = self.unary()?;
        while let Some(Tok::Op(op @ ('*' | '/'))) = self.peek() {
            let op = *op;
            self.pos += 1;
            let start = self.span().start;
            let rhs = self.unary()?;
            let end = self.toks.get(self.pos - 1).map_or(start, |t| t.1.end);
            let at = |kind| ExprError { kind, span: start..end };
            if op == '*' {
                let n = checked_mul(&acc.0, &rhs.0, &mut self.work).map_err(at)?;
                acc = if rhs.1 == one() {
                    (n, acc.1)
                } else {
                    let d = checked_mul(&acc.1, &rhs.1, &mut self.work).map_err(at)?;
                    reduce_fraction(&n, &d).expect("a product of non-zero denominators")
                };
            } else {
                let (rn, rd) = rhs;
                match rn.as_constant() {
                    Some(c) if c.is_zero() => {
                        return self.err(ExprErrorKind::DivisionByZero, start..end);
                    }
                    Some(c) => {
                        let n = if rd == one() {
                            acc.0
                        } else {
                            checked_mul(&acc.0, &rd, &mut self.work).map_err(at)?
                        };
                        acc = (n.scale(&(Q::from_integer(1.into()) / c)), acc.1);
                    }
                    None if !self.fractions => {
                        return self.err(
                            ExprErrorKind::DivisionBySymbol(self.src[start..end].to_string()),
                            start..end,
                        );
                    }
                    None if rn.vars().contains(&0) => {
                        let variable = self
                            .scope
                            .known_names()
                            .into_iter()
                            .find(|k| self.scope.resolve(k) == Some(Binding::Var(0)))
                            .unwrap_or_else(|| "qbar".into());
                        let divisor = self.src[start..end].to_string();
                        return self.err(ExprErrorKind::DivisionByVariable { divisor, variable }, start..end);
                    }
                    None => {
                        let n = checked_mul(&acc.0, &rd, &mut self.work).map_err(at)?;
                        let d = checked_mul(&acc.1, &rn, &mut self.work).map_err(at)?;
                        acc = reduce_fraction(&n, &d).expect("a non-zero divisor");
                    }
                }
            }
        }
        Ok(acc)
    }

    fn unary(&mut self) -> Result<Frac, ExprError> {
        self.depth += 1;
        let out = self.unary_inner();
        self.depth -= 1;
        out
    }

    fn unary_inner(&mut self) -> Result<Frac, ExprError> {
        if self.depth > MAX_NESTING {
            return self.err(ExprErrorKind::TooDeep, self.span());
        }
        match self.peek() {
            Some(Tok::Op('-')) => {
                self.pos += 1;
                let (n, d) = self.unary()?;
                Ok((n.neg(), d))
            }
            Some(Tok::Op('+')) => {
                self.pos += 1;
                self.unary()
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Result<Frac, ExprError> {
        let start = self.span().start;
        let base = self.atom()?;
        if let Some(Tok::Op('^')) = self.peek() {
            self.pos += 1;
            let e = self.exponent()?;
            let end = self.toks.get(self.pos - 1).map_or(start, |t| t.1.end);
            let at = |kind| ExprError { kind, span: start..end };
            let n = checked_pow(&base.0, e, &mut self.work).map_err(at)?;
            let d = if base.1 == one() {
                base.1
            } else {
                checked_pow(&base.1, e, &mut self.work).map_err(at)?
            };
            return Ok((n, d));
        }
        Ok(base)
    }

    fn exponent(&mut self) -> Result<u32, ExprError> {
        let span = self.span();
        let parens = matches!(self.peek(), Some(Tok::LParen));
        if parens {
            self.pos += 1;
        }
        let (tok, tspan) = match self.toks.get(self.pos) {
            Some(t) => t.clone(),
            None => return self.err(ExprErrorKind::UnexpectedEnd("an exponent"), span),
        };
        let e = match tok {
            Tok::Op('-') => return self.err(ExprErrorKind::NegativePower, tspan),
            Tok::Num(text) => {
                if !text.bytes().all(|b| b.is_ascii_digit() || b == b'_') {
                    return self.err(ExprErrorKind::NonIntegerPower, tspan);
                }
                let value: num_bigint::BigUint = text.replace('_', "").parse().map_err(|_| ExprError {
                    kind: ExprErrorKind::NonIntegerPower,
                    span: tspan.clone(),
                })?;
                match value.to_u32().filter(|&e| e <= MAX_EXPONENT) {
                    Some(e) => e,
                    None => return self.err(ExprErrorKind::PowerTooLarge(text), tspan),
                }
            }
            _ => return self.err(ExprErrorKind::NonIntegerPower, tspan),
        };
        self.pos += 1;
        if parens {
            match self.peek() {
                Some(Tok::RParen) => self.pos += 1,
                _ => return self.err(ExprErrorKind::NonIntegerPower, self.span()),
            }
        }
        if let Some(Tok::Op('^')) = self.peek() {
            // x^2^3 is ambiguous to most readers; ask for parentheses.
            return self.err(
                ExprErrorKind::UnexpectedToken {
                    found: "^".into(),
                    expected: "parentheses around a repeated power",
                },
                self.span(),
            );
        }
        Ok(e)
    }

    fn atom(&mut self) -> Result<Frac, ExprError> {
        let (tok, span) = match self.toks.get(self.pos) {
            Some(t) => t.clone(),
            None => {
                return self.err(ExprErrorKind::UnexpectedEnd("a number, a symbol or `(`"), self.span());
            }
        };
        self.pos += 1;
        let value = match tok {
            Tok::Num(text) => {
                let q = parse_rational(&text).map_err(|e| ExprError {
                    kind: ExprErrorKind::Number(e),
                    span: span.clone(),
                })?;
                MPoly::constant(q)
            }
            Tok::Ident(name) => {
                if let Some(Tok::LParen) = self.peek() {
                    return self.err(ExprErrorKind::UnknownFunction(name), span);
                }
                match self.scope.resolve(&name) {
                    Some(Binding::Var(v)) => MPoly::var(v),
                    Some(Binding::Value(q)) => MPoly::constant(q),
                    Some(Binding::Forbidden(reason)) => {
                        return self.err(ExprErrorKind::Forbidden { name, reason }, span);
                    }
                    None if ["nan", "inf", "infinity"].contains(&name.to_ascii_lowercase().as_str()) => {
                        return self.err(ExprErrorKind::NotFinite(name), span);
                    }
                    None if is_pi(&name) => MPoly::constant(pi()),
                    None => {
                        let known = self.scope.known_names();
                        let variable = known
                            .iter()
                            .find(|k| self.scope.resolve(k) == Some(Binding::Var(0)))
                            .filter(|v| **v != name && VARIABLE_SPELLINGS.contains(&name.as_str()));
                        if let Some(variable) = variable {
                            let variable = variable.clone();
                            return self.err(ExprErrorKind::NotTheVariable { name, variable }, span);
                        }
                        let suggestion = closest(&name, &known);
                        return self.err(ExprErrorKind::UnknownSymbol { name, suggestion }, span);
                    }
                }
            }
            Tok::LParen => {
                let inner = self.expr()?;
                match self.peek() {
                    Some(Tok::RParen) => self.pos += 1,
                    _ => return self.err(ExprErrorKind::Unbalanced, span),
                }
                return self.no_operand_after(inner);
            }
            Tok::RParen => return self.err(ExprErrorKind::Unbalanced, span),
            Tok::Op(c) => {
                return self.err(
                    ExprErrorKind::UnexpectedToken {
                        found: c.to_string(),
                        expected: "a number, a symbol or `(`",
                    },
                    span,
                );
            }
        };
        self.no_operand_after((value, one()))
    }

    /// Two operands side by side (`2qbar`, `2 (x)`) is a missing operator.
    fn no_operand_after(&self, value: Frac) -> Result<Frac, ExprError> {
        if let Some((Tok::Num(t) | Tok::Ident(t), s)) = self.toks.get(self.pos) {
            return self.err(ExprErrorKind::MissingOperator(t.clone()), s.clone());
        }
        if let Some((Tok::LParen, s)) = self.toks.get(self.pos) {
            return self.err(ExprErrorKind::MissingOperator("(".into()), s.clone());
        }
        Ok(value)
    }
}

/// Parses `src` into an exact polynomial, resolving names through `scope`.
///
/// ```
/// use aeropoly::domain::rat;
/// use aeropoly::model::expr::{parse_expression, Binding, Scope};
/// use aeropoly::poly::MPoly;
/// struct OnlyQbar;
/// impl Scope for OnlyQbar {
///     fn resolve(&self, n: &str) -> Option<Binding> { (n == "qbar").then_some(Binding::Var(0)) }
///     fn known_names(&self) -> Vec<String> { vec!["qbar".into()] }
/// }
/// let p = parse_expression("-0.5*qbar", &OnlyQbar).unwrap();
/// assert_eq!(p, MPoly::var(0).scale(&rat(-1, 2)));
/// assert!(parse_expression("1/qbar", &OnlyQbar).is_err());
/// ```
pub fn parse_expression(src: &str, scope: &dyn Scope) -> Result<MPoly, ExprError> {
    parse(src, scope, false).map(|(n, _)| n)
}

/// Parses `src` into an exact fraction `(N, D)` in lowest terms, `D` with
/// coprime integer coefficients and a positive leading term (`D = 1` for a
/// polynomial). Division by any non-zero expression in the free symbols and
/// parameters is allowed; division by one containing the variable
/// (`Binding::Var(0)`) is [`ExprErrorKind::DivisionByVariable`].
///
/// ```
/// use aeropoly::domain::int;
/// use aeropoly::model::expr::{parse_fraction, Binding, Scope};
/// use aeropoly::poly::MPoly;
/// struct S;
/// impl Scope for S {
///     fn resolve(&self, n: &str) -> Option<Binding> {
///         match n { "qbar" => Some(Binding::Var(0)), "d" => Some(Binding::Var(1)), _ => None }
///     }
///     fn known_names(&self) -> Vec<String> { vec!["qbar".into(), "d".into()] }
/// }
/// let (n, d) = parse_fraction("4*qbar/d^3", &S).unwrap();
/// assert_eq!((n, d), (MPoly::var(0).scale(&int(4)), MPoly::var(1).pow(3)));
/// assert!(parse_fraction("1/qbar", &S).is_err());
/// ```
pub fn parse_fraction(src: &str, scope: &dyn Scope) -> Result<(MPoly, MPoly), ExprError> {
    let (n, d) = parse(src, scope, true)?;
    Ok(reduce_fraction(&n, &d).expect("denominators are non-zero"))
}

fn parse(src: &str, scope: &dyn Scope, fractions: bool) -> Result<Frac, ExprError> {
    if src.len() > MAX_EXPRESSION_LEN {
        return Err(ExprError {
            kind: ExprErrorKind::TooLong,
            span: 0..0,
        });
    }
    let toks = tokenize(src)?;
    if toks.is_empty() {
        return Err(ExprError {
            kind: ExprErrorKind::Empty,
            span: 0..src.len(),
        });
    }
    let mut p = Parser {
        src,
        toks,
        pos: 0,
        scope,
        depth: 0,
        work: 0,
        fractions,
    };
    let value = p.expr()?;
    if let Some((tok, span)) = p.toks.get(p.pos) {
        let kind = match tok {
            Tok::RParen => ExprErrorKind::Unbalanced,
            _ => ExprErrorKind::UnexpectedToken {
                found: p.src[span.clone()].to_string(),
                expected: "an operator",
            },
        };
        return Err(ExprError {
            kind,
            span: span.clone(),
        });
    }
    Ok(value)
}

/// The known name closest to `name` by edit distance, if it is close enough
/// to be a likely typo.
pub fn closest(name: &str, known: &[String]) -> Option<String> {
    let limit = (name.chars().count() / 3).max(1);
    known
        .iter()
        .map(|k| (edit_distance(name, k), k))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, k)| k.clone())
}

/// Optimal string alignment distance: insertions, deletions, substitutions
/// and transpositions of neighbours (`rsh` → `rhs`) each cost 1.
fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, x) in d[0].iter_mut().enumerate() {
        *x = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = v;
        }
    }
    d[a.len()][b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::domain::{int, rat};

    struct S;
    impl Scope for S {
        fn resolve(&self, n: &str) -> Option<Binding> {
            match n {
                "qbar" => Some(Binding::Var(0)),
                "k" => Some(Binding::Var(1)),
                "G" => Some(Binding::Value(rat(3, 2))),
                "theta1" => Some(Binding::Forbidden("a dof may not appear in a matrix entry".into())),
                _ => None,
            }
        }
        fn known_names(&self) -> Vec<String> {
            vec!["qbar".into(), "k".into(), "G".into(), "theta1".into()]
        }
    }

    fn parse(s: &str) -> Result<MPoly, ExprError> {
        parse_expression(s, &S)
    }

    fn kind(s: &str) -> ExprErrorKind {
        parse(s).unwrap_err().kind
    }

    #[test]
    fn pi_is_an_exact_rational_constant() {
        assert_eq!(parse("pi").unwrap(), MPoly::constant(pi()));
        assert_eq!(parse("-0.18*π").unwrap(), MPoly::constant(pi() * rat(-18, 100)));
        let err = pi() - rat(314_159_265_358_979, 100_000_000_000_000);
        assert!(
            err > Q::zero() && err < rat(1, 100_000_000_000_000),
            "π − 3.14159265358979 = {err}"
        );
        assert!(uses_pi("1 - 0.18*pi*qbar", &S));
        assert!(!uses_pi("1 - qbar", &S));
    }

    #[test]
    fn unicode_letters_make_identifiers() {
        struct Greek;
        impl Scope for Greek {
            fn resolve(&self, n: &str) -> Option<Binding> {
                match n {
                    "q" => Some(Binding::Var(0)),
                    "θ1" => Some(Binding::Var(1)),
                    _ => None,
                }
            }
            fn known_names(&self) -> Vec<String> {
                vec!["q".into(), "θ1".into()]
            }
        }
        assert_eq!(parse_expression("2*θ1", &Greek).unwrap(), MPoly::var(1).scale(&int(2)));
        // The model's variable is `q`: `qbar` gets a hint naming it.
        let e = parse_expression("1 - qbar", &Greek).unwrap_err();
        assert_eq!(
            e.kind,
            ExprErrorKind::NotTheVariable {
                name: "qbar".into(),
                variable: "q".into()
            }
        );
        assert_eq!(e.span, 4..8);
    }

    #[test]
    fn precedence_and_exact_numbers() {
        let q = MPoly::var(0);
        assert_eq!(parse("-qbar^2").unwrap(), q.mul(&q).neg());
        assert_eq!(parse("9/10*qbar").unwrap(), q.scale(&rat(9, 10)));
        assert_eq!(
            parse("2 - qbar/2").unwrap(),
            MPoly::constant(int(2)).sub(&q.scale(&rat(1, 2)))
        );
        assert_eq!(parse("(1 + qbar)^2").unwrap(), MPoly::constant(int(1)).add(&q).pow(2));
        assert_eq!(parse("1e-3").unwrap(), MPoly::constant(rat(1, 1000)));
        assert_eq!(parse("G*2").unwrap(), MPoly::constant(int(3)));
        assert_eq!(
            parse("-2 - k*qbar").unwrap(),
            MPoly::constant(int(-2)).sub(&MPoly::var(1).mul(&q))
        );
        assert_eq!(parse("2^(3)").unwrap(), MPoly::constant(int(8)));
        assert_eq!(parse("1/(2/3)").unwrap(), MPoly::constant(rat(3, 2)));
    }

    #[test]
    fn errors_name_the_problem_and_place() {
        assert!(matches!(kind("1/qbar"), ExprErrorKind::DivisionBySymbol(s) if s == "qbar"));
        assert_eq!(kind("1/(qbar-qbar)"), ExprErrorKind::DivisionByZero);
        assert_eq!(kind("qbar^-1"), ExprErrorKind::NegativePower);
        assert_eq!(kind("qbar^0.5"), ExprErrorKind::NonIntegerPower);
        assert_eq!(kind("qbar^k"), ExprErrorKind::NonIntegerPower);
        assert!(matches!(kind("qbar^5000"), ExprErrorKind::PowerTooLarge(_)));
        assert!(matches!(kind("2qbar"), ExprErrorKind::MissingOperator(_)));
        assert_eq!(kind("(1 + qbar"), ExprErrorKind::Unbalanced);
        assert_eq!(kind("1 + qbar)"), ExprErrorKind::Unbalanced);
        assert_eq!(kind("  "), ExprErrorKind::Empty);
        assert!(matches!(kind("1 +"), ExprErrorKind::UnexpectedEnd(_)));
        assert!(matches!(kind("1 $ 2"), ExprErrorKind::UnexpectedChar('$')));
        assert!(matches!(kind("theta1 + 1"), ExprErrorKind::Forbidden { .. }));
        assert!(matches!(kind("sin(qbar)"), ExprErrorKind::UnknownFunction(_)));
        match kind("qbr + 1") {
            ExprErrorKind::UnknownSymbol { name, suggestion } => {
                assert_eq!(name, "qbr");
                assert_eq!(suggestion.as_deref(), Some("qbar"));
            }
            k => panic!("{k:?}"),
        }
        let e = parse("1 + 2*qbr").unwrap_err();
        assert_eq!(e.span, 6..9);
        assert!(e.to_string().contains("column 7"), "{e}");
        assert!(matches!(kind("1e99999"), ExprErrorKind::Number(_)));
        assert!(matches!(kind("2*NaN"), ExprErrorKind::NotFinite(s) if s == "NaN"));
        assert!(matches!(kind("-Infinity"), ExprErrorKind::NotFinite(_)));
    }

    #[test]
    fn fractions_divide_by_symbols_but_not_by_the_variable() {
        let (q, k) = (MPoly::var(0), MPoly::var(1));
        let frac = |s: &str| parse_fraction(s, &S);
        // `k` is a free symbol here (Var(1)); `G` a parameter (3/2).
        assert_eq!(frac("qbar/k").unwrap(), (q.clone(), k.clone()));
        assert_eq!(frac("4*G*qbar^2/k^3").unwrap(), (q.mul(&q).scale(&int(6)), k.pow(3)));
        // Lowest terms, the denominator normalised, constants to the numerator.
        assert_eq!(
            frac("k^2/(2*k)").unwrap(),
            (k.scale(&rat(1, 2)), MPoly::constant(int(1)))
        );
        assert_eq!(frac("1/(-2*k)").unwrap(), (MPoly::constant(rat(-1, 2)), k.clone()));
        assert_eq!(frac("1/(1/k)").unwrap(), (k.clone(), MPoly::constant(int(1))));
        let one = MPoly::constant(int(1));
        assert_eq!(
            frac("1/k + 1/(k+1)").unwrap(),
            (k.scale(&int(2)).add(&one), k.mul(&k).add(&k))
        );
        assert_eq!(frac("(qbar/k)^2").unwrap(), (q.mul(&q), k.mul(&k)));
        assert_eq!(frac("qbar/G").unwrap(), (q.scale(&rat(2, 3)), one.clone()));
        // Polynomials parse as before, with denominator 1.
        assert_eq!(frac("2 - qbar/2").unwrap().1, one);
        // The variable may not divide, even inside a fraction.
        match kind_of(frac("1/(k*qbar)")) {
            ExprErrorKind::DivisionByVariable { divisor, variable } => {
                assert_eq!((divisor.as_str(), variable.as_str()), ("(k*qbar)", "qbar"));
            }
            k => panic!("{k:?}"),
        }
        assert!(matches!(
            kind_of(frac("k/(qbar/k)")),
            ExprErrorKind::DivisionByVariable { .. }
        ));
        assert_eq!(kind_of(frac("1/(k-k)")), ExprErrorKind::DivisionByZero);
        assert_eq!(kind_of(frac("1/(k/k - 1)")), ExprErrorKind::DivisionByZero);
        assert!(matches!(kind_of(frac("1/theta1")), ExprErrorKind::Forbidden { .. }));
        // Without fractions (outputs, [expected], mass): still refused, saying where it is allowed.
        let e = parse("qbar/k").unwrap_err();
        assert!(matches!(&e.kind, ExprErrorKind::DivisionBySymbol(s) if s == "k"));
        assert!(e.to_string().contains("matrix entries and `rhs` only"), "{e}");
    }

    fn kind_of<T: std::fmt::Debug>(r: Result<T, ExprError>) -> ExprErrorKind {
        r.unwrap_err().kind
    }

    #[test]
    fn suggestions_allow_a_transposition() {
        let known = ["rhs".to_string(), "theta2".to_string(), "theta1".to_string()];
        assert_eq!(closest("rsh", &known).as_deref(), Some("rhs"));
        assert_eq!(closest("thtea2", &known).as_deref(), Some("theta2"));
        assert_eq!(closest("xyz", &known), None);
    }

    #[test]
    fn limits_refuse_before_the_work() {
        assert_eq!(kind("(qbar^1000)^1000"), ExprErrorKind::DegreeTooLarge);
        assert_eq!(kind("qbar^600 * qbar^600"), ExprErrorKind::DegreeTooLarge);
        assert_eq!(kind("(10^1000)^1000"), ExprErrorKind::CoefficientTooLarge);
        let deep = format!("{}qbar{}", "(".repeat(5000), ")".repeat(5000));
        assert_eq!(kind(&deep), ExprErrorKind::TooDeep);
        assert_eq!(kind(&"-".repeat(5000)), ExprErrorKind::TooDeep);
        let ok = format!("{}qbar{}", "(".repeat(150), ")".repeat(150));
        assert_eq!(parse(&ok).unwrap(), MPoly::var(0));
        assert_eq!(parse("(qbar + 1)^100").unwrap().len(), 101);
        // The work budget is per expression: many affordable products add up.
        let many = vec!["(qbar + 1)^700"; 24].join(" + ");
        assert_eq!(kind(&many), ExprErrorKind::TooManyTerms);
    }
}
