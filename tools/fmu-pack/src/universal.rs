//! A universal ("fat") Mach-O library from thin ones, as Apple's `lipo -create` writes it: FMI 2.0
//! has one macOS folder, `binaries/darwin64`, and FMI 2 importers on Apple silicon (fmpy,
//! OpenModelica) load from it on both architectures, so it holds the x86_64 and the arm64 dylib
//! in one file (Reference-FMUs merge their macOS binaries the same way).
//!
//! Layout (`<mach-o/fat.h>`, all big-endian): `fat_header { magic = 0xcafebabe, nfat_arch }`,
//! then one `fat_arch { cputype, cpusubtype, offset, size, align }` per slice, then the slices,
//! each at an offset that is a multiple of 2^align (2^14 for arm64's 16 KiB pages, 2^12 for
//! x86_64), unchanged.

/// MH_MAGIC_64 as it reads in a little-endian thin Mach-O file.
const MH_MAGIC_64: u32 = 0xfeed_facf;
const FAT_MAGIC: u32 = 0xcafe_babe;
const CPU_TYPE_X86_64: u32 = 0x0100_0007;
const CPU_TYPE_ARM64: u32 = 0x0100_000c;

/// A slice to merge: its file name (for messages) and its bytes.
pub type Slice<'a> = (&'a str, &'a [u8]);

/// (cputype, cpusubtype) of a thin little-endian 64-bit Mach-O file.
fn cpu(name: &str, bytes: &[u8]) -> Result<(u32, u32), String> {
    let word = |at: usize| {
        bytes
            .get(at..at + 4)
            .map(|b| u32::from_le_bytes(b.try_into().unwrap()))
    };
    match (word(0), word(4), word(8)) {
        (Some(MH_MAGIC_64), Some(cputype), Some(subtype)) => Ok((cputype, subtype)),
        _ => Err(format!(
            "{name}: not a thin 64-bit Mach-O file (magic {:#x?}, wanted {MH_MAGIC_64:#x})",
            word(0)
        )),
    }
}

fn align_log2(cputype: u32) -> u32 {
    if cputype == CPU_TYPE_ARM64 {
        14
    } else {
        12
    }
}

/// The universal file of `slices` (name, bytes), in the order given; refuses anything but thin
/// 64-bit Mach-O files of x86_64 or arm64, or two slices of one CPU type.
pub fn universal(slices: &[Slice]) -> Result<Vec<u8>, String> {
    if slices.is_empty() {
        return Err("a universal Mach-O file needs at least one slice".into());
    }
    let mut cpus: Vec<(u32, u32)> = Vec::new();
    for (name, bytes) in slices {
        let (cputype, subtype) = cpu(name, bytes)?;
        if cputype != CPU_TYPE_X86_64 && cputype != CPU_TYPE_ARM64 {
            return Err(format!(
                "{name}: CPU type {cputype:#x} is neither x86_64 nor arm64"
            ));
        }
        if cpus.iter().any(|&(c, _)| c == cputype) {
            return Err(format!("{name}: a second slice of CPU type {cputype:#x}"));
        }
        cpus.push((cputype, subtype));
    }
    let header_len = 8 + 20 * slices.len();
    let mut out =
        Vec::with_capacity(header_len + slices.iter().map(|s| s.1.len() + 16384).sum::<usize>());
    out.extend(FAT_MAGIC.to_be_bytes());
    out.extend((slices.len() as u32).to_be_bytes());
    let mut offset = header_len;
    let mut placed = Vec::new();
    for ((_, bytes), &(cputype, subtype)) in slices.iter().zip(&cpus) {
        let align = align_log2(cputype);
        offset = offset.next_multiple_of(1 << align);
        let field = |v: usize, what: &str| {
            u32::try_from(v).map_err(|_| format!("the slice's {what} {v} does not fit 32 bits"))
        };
        for v in [
            cputype,
            subtype,
            field(offset, "offset")?,
            field(bytes.len(), "size")?,
            align,
        ] {
            out.extend(v.to_be_bytes());
        }
        placed.push(offset);
        offset += bytes.len();
    }
    for ((_, bytes), at) in slices.iter().zip(placed) {
        out.resize(at, 0);
        out.extend_from_slice(bytes);
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn thin(cputype: u32, len: usize) -> Vec<u8> {
        let mut b = vec![0xab; len];
        b[..4].copy_from_slice(&MH_MAGIC_64.to_le_bytes());
        b[4..8].copy_from_slice(&cputype.to_le_bytes());
        b[8..12].copy_from_slice(&3u32.to_le_bytes());
        b
    }

    fn be(b: &[u8], at: usize) -> u32 {
        u32::from_be_bytes(b[at..at + 4].try_into().unwrap())
    }

    #[test]
    fn each_slice_lies_unchanged_at_its_aligned_offset() {
        let (x, a) = (thin(CPU_TYPE_X86_64, 5000), thin(CPU_TYPE_ARM64, 7001));
        let fat = universal(&[("x", &x), ("a", &a)]).unwrap();
        assert_eq!((be(&fat, 0), be(&fat, 4)), (FAT_MAGIC, 2));
        for (i, (slice, cputype, align)) in [(&x, CPU_TYPE_X86_64, 12), (&a, CPU_TYPE_ARM64, 14)]
            .into_iter()
            .enumerate()
        {
            let arch = 8 + 20 * i;
            let (off, size) = (be(&fat, arch + 8) as usize, be(&fat, arch + 12) as usize);
            assert_eq!((be(&fat, arch), be(&fat, arch + 4)), (cputype, 3));
            assert_eq!((be(&fat, arch + 16), off % (1 << align)), (align, 0));
            assert_eq!(&fat[off..off + size], &slice[..]);
        }
        assert_eq!(be(&fat, 8 + 8), 4096);
        assert_eq!(
            be(&fat, 28 + 8),
            16384,
            "arm64 after x86_64's 5000 bytes, on 16 KiB"
        );
        assert_eq!(fat.len(), 16384 + 7001);
    }

    #[test]
    fn anything_but_thin_x86_64_and_arm64_slices_is_refused_by_name() {
        let x = thin(CPU_TYPE_X86_64, 64);
        let ppc = thin(0x0100_0012, 64);
        let cases: [(&[Slice], &str); 4] = [
            (&[], "at least one slice"),
            (
                &[("lib.so", b"\x7fELF\x02\x01\x01\0\0\0\0\0")],
                "lib.so: not a thin 64-bit Mach-O file",
            ),
            (
                &[("ppc.dylib", &ppc)],
                "ppc.dylib: CPU type 0x1000012 is neither x86_64 nor arm64",
            ),
            (
                &[("a", &x), ("b", &x)],
                "b: a second slice of CPU type 0x1000007",
            ),
        ];
        for (slices, want) in cases {
            let err = universal(slices).unwrap_err();
            assert!(err.contains(want), "{err}");
        }
    }
}
