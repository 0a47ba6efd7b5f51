//! Arbitrary bytes as a BVH file through the importer: the parser and the import must refuse
//! or accept, never panic, and within small limits (the importer's own, set here) never
//! allocate a clip beyond them; a rig written that loads is solved, sampled and deformed.

#![no_main]

use libfuzzer_sys::fuzz_target;
use toonbend::Rig;
use toonbend::bvh::{Bvh, ImportOptions, Plane, import};

fuzz_target!(|data: &[u8]| {
    // The first byte picks the plane and the rate, the rest is the file.
    let Some((&choice, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let bvh = match Bvh::parse(text) {
        Ok(bvh) => bvh,
        Err(e) => {
            assert!(e.line >= 1 && !e.to_string().is_empty());
            return;
        }
    };
    let options = ImportOptions {
        plane: [Plane::Auto, Plane::Sagittal, Plane::Frontal][usize::from(choice % 3)],
        fps: [24.0, 1000.0, 0.5][usize::from(choice / 3 % 3)],
        first_frame: usize::from(choice / 9 % 2),
        level_floor: choice & 0x80 == 0,
        limits: toonbend_fuzz::limits(),
        ..ImportOptions::default()
    };
    let Ok(imported) = import(&bvh, &options) else {
        return;
    };
    assert!(imported.report.frames as u64 <= u64::from(options.limits.max_frames));
    let limits = toonbend::Limits {
        file_may_raise: true,
        ..toonbend_fuzz::limits()
    };
    if let Ok(rig) = Rig::from_json_with_limits(&imported.to_json(), &limits) {
        toonbend_fuzz::exercise(&rig);
    }
});
