//! One frame of bubbles: the app that draws it and what it decides.

pub mod app;
pub mod bubble;
pub mod film;
pub mod look;
pub mod memory;
pub mod mode;
pub mod ordering;
pub mod pass_timer;
pub mod silhouette;
pub mod tessellation;
