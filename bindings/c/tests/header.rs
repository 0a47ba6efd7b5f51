//! The committed header must be what cbindgen makes of the source, as the committed JSON
//! Schema must be what the file form makes.

use std::path::PathBuf;

const HEADER: &str = "include/toonbend.h";

#[test]
fn committed_header_matches_the_source() {
    let crate_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(crate_dir.join("cbindgen.toml")).expect("cbindgen.toml reads");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_crate(&crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen reads the crate")
        .write(&mut generated);
    let generated = String::from_utf8(generated).expect("the header is UTF-8");
    let path = crate_dir.join(HEADER);
    if std::env::var_os("TOONBEND_BLESS").is_some() {
        std::fs::write(&path, &generated).unwrap();
        panic!("{HEADER} regenerated because TOONBEND_BLESS is set; run again without it");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "bindings/c/{HEADER} differs from what cbindgen makes of bindings/c/src; regenerate it \
         with TOONBEND_BLESS=1 cargo test -p toonbend-c --test header (then run again without it)"
    );
}
