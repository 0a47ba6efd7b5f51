//! Arbitrary bytes as a rig file: the loader must refuse or accept, never panic; an accepted
//! rig must solve, sample and deform to finite numbers.

#![no_main]

use libfuzzer_sys::fuzz_target;
use toonbend::Rig;

fuzz_target!(|data: &[u8]| {
    match Rig::from_slice(data, &toonbend_fuzz::limits()) {
        Ok(rig) => toonbend_fuzz::exercise(&rig),
        Err(e) => {
            // Every refusal says something.
            assert!(!e.to_string().is_empty());
        }
    }
});
