//! Soap bubbles after the 2014 EDAN35 project: translucency, simplex-noise wobble and
//! colour, a physically built thin-film gradient, and a dynamic cube map per bubble.
#![warn(missing_docs)]

pub mod app;
pub mod assets;
pub mod bench;
pub mod bubble;
pub mod demo;
mod error;
pub mod gradient;
pub mod look;
pub mod memory;
pub mod mode;
pub mod noise;
pub mod ordering;
pub mod plot;
pub mod probe;
pub mod reflections;
pub mod scene;
pub mod settings;
pub mod spectrum;
pub mod thin_film;

pub use error::Error;
