//! Files at the edge: CSV tables in and out, and the forward run's input table.

pub mod csv;
pub mod inputs;
