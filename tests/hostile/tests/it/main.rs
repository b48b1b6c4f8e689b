//! The tests of `auv-hostile` in one binary: the suite itself ([`suite`]), its own parts
//! ([`child`], [`description`]), and [`panic`]: the `fmi2` layer's answer to a model that
//! panics. That check exports a model's C symbols, so it needs a test binary without other
//! FMI exports; this one loads the FMUs it drives from their archives.

mod child;
mod description;
mod panic;
mod suite;
