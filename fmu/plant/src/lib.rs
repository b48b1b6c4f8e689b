//! AuvPlant FMU.
