//! Files at the edge: CSV tables in and out, MAT v4 results out, and the forward run's input
//! table.

pub mod csv;
pub mod inputs;
pub mod mat;
