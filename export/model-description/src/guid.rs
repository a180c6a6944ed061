//! The GUID is a hash of the model description (written with a placeholder in place of the
//! GUID), so any change of the interface changes it and an unchanged one keeps it.

pub(crate) const PLACEHOLDER: &str = "{00000000-0000-0000-0000-000000000000}";

fn fnv1a64(seed: u64, bytes: &[u8]) -> u64 {
    bytes.iter().fold(seed, |h, &b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

/// A UUID-shaped 128-bit hash of `text` (two FNV-1a passes with different offsets).
pub fn guid_of(text: &str) -> String {
    let a = fnv1a64(0xcbf2_9ce4_8422_2325, text.as_bytes());
    let b = fnv1a64(0x6c62_272e_07bb_0142, text.as_bytes());
    format!(
        "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
        a >> 32,
        (a >> 16) & 0xffff,
        a & 0xffff,
        b >> 48,
        b & 0xffff_ffff_ffff
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn guid_is_stable_and_sensitive() {
        let g = guid_of("abc");
        assert_eq!(g, guid_of("abc"));
        assert_ne!(g, guid_of("abd"));
        assert_eq!(g.len(), PLACEHOLDER.len());
        assert!(g.starts_with('{') && g.ends_with('}'));
    }
}
