//! Fuzzes the Radiance HDR panorama loader: any bytes must give a panorama or an error,
//! never a panic, and a panorama holds only finite, non-negative texels.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let path = std::path::Path::new("fuzz.hdr");
    if let Ok(p) = framework::image_io::decode_hdr_panorama(data.to_vec(), path) {
        assert_eq!(p.rgb.len(), (p.width * p.height) as usize);
        assert!(p.rgb.iter().flatten().all(|v| v.is_finite() && *v >= 0.0));
    }
});
