//! Rigs of valid shape with extreme numbers: each must load (it is within every range), and
//! solve, sample and deform to finite numbers.

#![no_main]

use libfuzzer_sys::fuzz_target;
use toonbend::Rig;
use toonbend_fuzz::extreme::ExtremeRig;

fuzz_target!(|spec: ExtremeRig| {
    let text = spec.0.to_string();
    match Rig::from_json_with_limits(&text, &toonbend_fuzz::limits()) {
        Ok(rig) => toonbend_fuzz::exercise(&rig),
        Err(e) => panic!("a rig within every range was refused: {e}\n{text}"),
    }
});
