//! The program around the renderer: scene files, settings, the window demo, assets.

pub mod args;
pub mod assets;
pub mod commands;
pub mod demo;
pub mod frame_pattern;
pub mod live_scene;
pub mod panel;
pub mod scene;
pub mod settings;
