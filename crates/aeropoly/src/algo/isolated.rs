//! The result of isolating one real root: the root itself or an open bracket
//! holding exactly one root. Shared by isolation ([`super::descartes`]),
//! refinement ([`super::refine`]) and the rational-root test.

use crate::domain::Q;

/// An isolated real root.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Isolated {
    /// The root itself, found exactly.
    Exact(Q),
    /// An open interval `(lo, hi)`, `lo < hi`, holding exactly one root.
    Open(Q, Q),
}

impl Isolated {
    /// The lower end (the root itself if exact).
    pub fn lo(&self) -> &Q {
        match self {
            Isolated::Exact(x) | Isolated::Open(x, _) => x,
        }
    }

    /// The upper end (the root itself if exact).
    pub fn hi(&self) -> &Q {
        match self {
            Isolated::Exact(x) | Isolated::Open(_, x) => x,
        }
    }
}
