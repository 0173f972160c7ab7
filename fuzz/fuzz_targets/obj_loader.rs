//! Fuzzes the OBJ loader: any bytes must give a model or an error, never a panic, and a
//! model must be valid (indices in range, finite positions, unit normals).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("/nonexistent/fuzz.obj");
    if let Ok(model) = framework::obj::parse_obj(data.to_vec(), path, &mut framework::content_budget::ContentBudget::new(256 << 20)) {
        for part in &model.parts {
            part.mesh.validate().expect("a loaded mesh is valid");
            assert!(part.mesh.positions.iter().all(|p| p.is_finite()));
        }
    }
});
