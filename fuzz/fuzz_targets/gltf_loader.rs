//! Fuzzes the glTF loader: any bytes (JSON or binary glTF) must give a model or an
//! error, never a panic (the budget bounds what it may allocate), and a model's meshes must be valid.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("/nonexistent/fuzz.gltf");
    if let Ok(model) = framework::gltf_model::parse_gltf(data, path, &mut framework::content_budget::ContentBudget::new(256 << 20)) {
        for mesh in model.meshes.iter().flatten() {
            mesh.mesh.validate().expect("a loaded mesh is valid");
        }
    }
});
