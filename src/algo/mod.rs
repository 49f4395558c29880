//! Polynomial algorithms over ℚ: square-free decomposition, root bounds,
//! real-root isolation and refinement. Exact; no I/O, no `f64`.
