//! What needs no GL: optics, the gradient, the noise's CPU reference.

pub mod film_table;
pub mod gradient;
pub mod noise;
pub mod shape_modes;
pub mod spectrum;
pub mod thin_film;
