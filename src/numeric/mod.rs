//! Floating-point companions of the exact algorithms: conversion of exact
//! rationals to `f64` for display, and complex roots. Every float here is
//! either a display of an exact quantity or checked by a residual.
