//! Analysis on top of the inverse layer: the closed loop linearised by dual numbers, its
//! eigenvalues against fixed-step RK4's stability region (gain and step advice), and
//! input-output pairing by the relative gain array. Reads models and inverters; nothing below
//! depends on it.

pub mod linear;
pub mod pairing;
pub mod sensitivity;
pub mod stability;
