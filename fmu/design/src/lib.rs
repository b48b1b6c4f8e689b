//! Control design.
