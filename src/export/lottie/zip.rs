//! A dotLottie file: a ZIP archive holding `manifest.json` and the animation as
//! `a/ID.json` (dotLottie 2). Its entries are stored, not deflated: the archive is written in a
//! few dozen lines with nothing but a CRC-32, the same bytes on every run (every entry dated
//! 1980-01-01), and any ZIP reader opens it.

/// The archive of one animation `id` whose Lottie JSON is `json`.
#[must_use]
pub fn dotlottie(id: &str, json: &[u8]) -> Vec<u8> {
    let manifest = serde_json::json!({
        "version": "2",
        "generator": concat!("toonbend ", env!("CARGO_PKG_VERSION")),
        "animations": [ { "id": id } ],
    })
    .to_string();
    stored_zip(&[
        ("manifest.json", manifest.as_bytes()),
        (&format!("a/{id}.json"), json),
    ])
}

/// A ZIP archive of `files` (name, bytes), each stored as it is.
///
/// # Panics
/// If a file or the archive is 4 GiB or more (ZIP64 is not written), or has 65 536 entries.
fn stored_zip(files: &[(&str, &[u8])]) -> Vec<u8> {
    let size: usize = files.iter().map(|(n, b)| 76 + 2 * n.len() + b.len()).sum();
    let mut out = Vec::with_capacity(size + 22);
    let mut central = Vec::new();
    let u32_of = |n: usize| u32::try_from(n).expect("a ZIP entry under 4 GiB");
    for (name, bytes) in files {
        let offset = u32_of(out.len());
        let crc = crc32(bytes);
        // What the local header and the central directory share, from "version needed" on:
        // version 2.0, no flags, stored, time and date 0:00 on 1980-01-01, CRC, sizes, name.
        let mut common = Vec::with_capacity(26);
        common.extend_from_slice(&20u16.to_le_bytes());
        common.extend_from_slice(&0u16.to_le_bytes());
        common.extend_from_slice(&0u16.to_le_bytes());
        common.extend_from_slice(&0u16.to_le_bytes());
        common.extend_from_slice(&0x0021u16.to_le_bytes());
        common.extend_from_slice(&crc.to_le_bytes());
        common.extend_from_slice(&u32_of(bytes.len()).to_le_bytes());
        common.extend_from_slice(&u32_of(bytes.len()).to_le_bytes());
        let name_len = u16::try_from(name.len()).expect("a short entry name");
        common.extend_from_slice(&name_len.to_le_bytes());
        common.extend_from_slice(&0u16.to_le_bytes());

        out.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        out.extend_from_slice(&common);
        out.extend_from_slice(name.as_bytes());
        out.extend_from_slice(bytes);

        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&20u16.to_le_bytes());
        central.extend_from_slice(&common);
        // Comment length, disk, internal and external attributes, the local header's offset.
        central.extend_from_slice(&[0; 10]);
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name.as_bytes());
    }
    let (cd_offset, cd_size) = (u32_of(out.len()), u32_of(central.len()));
    out.extend_from_slice(&central);
    let entries = u16::try_from(files.len()).expect("fewer than 65536 entries");
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    out.extend_from_slice(&[0; 4]);
    out.extend_from_slice(&entries.to_le_bytes());
    out.extend_from_slice(&entries.to_le_bytes());
    out.extend_from_slice(&cd_size.to_le_bytes());
    out.extend_from_slice(&cd_offset.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    out
}

/// The CRC-32 of ZIP (reflected, polynomial 0xEDB88320).
fn crc32(bytes: &[u8]) -> u32 {
    const TABLE: [u32; 256] = {
        let mut table = [0u32; 256];
        let mut i = 0;
        while i < 256 {
            let mut c = i as u32;
            let mut k = 0;
            while k < 8 {
                c = if c & 1 != 0 {
                    0xEDB8_8320 ^ (c >> 1)
                } else {
                    c >> 1
                };
                k += 1;
            }
            table[i] = c;
            i += 1;
        }
        table
    };
    !bytes.iter().fold(!0u32, |c, &b| {
        TABLE[((c ^ u32::from(b)) & 0xff) as usize] ^ (c >> 8)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn crc32_of_the_check_string() {
        assert_eq!(crc32(b"123456789"), 0xCBF4_3926);
        assert_eq!(crc32(b""), 0);
    }

    #[test]
    fn the_archive_lists_both_entries_and_ends_with_its_directory() {
        let zip = dotlottie("walk", b"{}");
        assert_eq!(&zip[..4], b"PK\x03\x04");
        let end = zip.len() - 22;
        assert_eq!(&zip[end..end + 4], b"PK\x05\x06");
        assert_eq!(u16::from_le_bytes([zip[end + 10], zip[end + 11]]), 2);
        let text = String::from_utf8_lossy(&zip);
        assert!(text.contains("manifest.json") && text.contains("a/walk.json"));
        assert_eq!(zip, dotlottie("walk", b"{}"), "the same bytes every run");
    }
}
