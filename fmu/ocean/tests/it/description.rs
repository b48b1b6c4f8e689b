//! The checked-in model descriptions (FMI 2.0 and 3.0) are the text of the variable table, and
//! the table passes the strict checks.

fmi3::checked_in_descriptions!(auv_ocean::OceanCurrent);
