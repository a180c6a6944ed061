//! Zip bombs: what an archive inflates to is counted while inflating, whatever it declares,
//! and refused past the unpack limit (256 MiB by default, `--unpack-limit` to change it).

mod common;
mod crafted;

use std::path::Path;

use common::fixture_fmu;
use crafted::{
    fixture_with, is_empty, master_in, one_step, read_entries, scratch_and_tmp, write_zip, Entry,
};

const MIB: u64 = 1 << 20;

/// The master refused the archive (exit code 1) with every one of `parts` in its message, and
/// left its temporary directory `tmp` empty.
fn assert_refused(code: i32, stderr: &str, parts: &[&str], tmp: &Path) {
    assert_eq!(code, 1, "{stderr}");
    for part in parts {
        assert!(stderr.contains(part), "no '{part}' in:\n{stderr}");
    }
    assert!(is_empty(tmp), "the temporary directory was left behind");
}

/// The fixture plant with a stored `resources/table.bin` of 3 MiB, as `root/name`.
fn plant_with_a_3_mib_table(root: &Path, name: &str) -> std::path::PathBuf {
    let table = Entry::stored("resources/table.bin", &vec![7u8; 3 * MIB as usize]);
    fixture_with("Plant", vec![table], root, name)
}

#[test]
fn a_resource_bomb_with_a_lying_size_is_refused_at_the_default_limit() {
    let (root, tmp) = scratch_and_tmp("limits-bomb");
    // 300 MiB of zeros in 1.9 MB, declaring 1000 bytes.
    let bomb = Entry::bomb("resources/table.bin", b"", 0, 300 * MIB, 1000);
    let fmu = fixture_with("Plant", vec![bomb], &root, "bomb.fmu");
    assert!(std::fs::metadata(&fmu).unwrap().len() < 3 * MIB);
    let out = root.join("out.csv");
    let (code, _, stderr) = one_step(&mut master_in(&root, &tmp, None), &fmu, &out, &[]);
    let want = format!(
        "{}: cannot import FMU: archive entry 'resources/table.bin' inflates to more than",
        fmu.display()
    );
    let parts = [
        want.as_str(),
        "(it declares 1000): over the unpack limit of 268435456 bytes",
        "--unpack-limit",
    ];
    assert_refused(code, &stderr, &parts, &tmp);
}

#[test]
fn a_model_description_bomb_is_refused_before_it_fills_memory() {
    let (root, tmp) = scratch_and_tmp("limits-xml");
    let entries: Vec<Entry> = read_entries(&fixture_fmu("Plant"))
        .into_iter()
        .map(|e| {
            if e.name == "modelDescription.xml" {
                // The real XML, then 64 MiB of trailing blanks (still well-formed XML).
                Entry::bomb(&e.name, &e.data, b' ', 64 * MIB, e.data.len() as u32)
            } else {
                e
            }
        })
        .collect();
    let fmu = root.join("xml-bomb.fmu");
    write_zip(&fmu, &entries);
    let out = root.join("out.csv");
    let (code, _, stderr) = one_step(
        &mut master_in(&root, &tmp, None),
        &fmu,
        &out,
        &["--unpack-limit", "4M"],
    );
    let part = "archive entry 'modelDescription.xml' inflates to more than 4194304 bytes";
    assert_refused(code, &stderr, &[part], &tmp);
}

#[test]
fn the_unpack_limit_option_lowers_and_raises_the_limit() {
    let (root, tmp) = scratch_and_tmp("limits-option");
    let fmu = plant_with_a_3_mib_table(&root, "table.fmu");
    let out = root.join("out.csv");
    let run = |extra: &[&str]| one_step(&mut master_in(&root, &tmp, None), &fmu, &out, extra);

    let (code, _, stderr) = run(&["--unpack-limit", "2M"]);
    let parts = [
        "archive entry 'resources/table.bin' declares 3145728 bytes, ",
        "over the unpack limit of 2097152 bytes",
    ];
    assert_refused(code, &stderr, &parts, &tmp);
    for ok in [&["--unpack-limit", "8M"][..], &[]] {
        let (code, _, stderr) = run(ok);
        assert_eq!(code, 0, "{ok:?}: {stderr}");
    }
    for (bad, why) in [
        ("0", "not a whole number of bytes > 0"),
        ("2T", "unknown unit"),
    ] {
        let (code, _, stderr) = run(&["--unpack-limit", bad]);
        assert_eq!(code, 2, "{bad}: {stderr}");
        assert!(
            stderr.contains(&format!("--unpack-limit: '{bad}'")) && stderr.contains(why),
            "{stderr}"
        );
    }
}

#[test]
fn too_many_files_are_refused() {
    let (root, tmp) = scratch_and_tmp("limits-files");
    // MAX_FILES resources, and the binary is one more.
    let resources = (0..10_000)
        .map(|k| Entry::stored(&format!("resources/f{k}"), b""))
        .collect();
    let fmu = fixture_with("Plant", resources, &root, "many.fmu");
    let out = root.join("out.csv");
    let (code, _, stderr) = one_step(&mut master_in(&root, &tmp, None), &fmu, &out, &[]);
    let part = "is one file too many: at most 10000";
    assert_refused(code, &stderr, &[part], &tmp);
}

/// `--ssp`: the .ssd, the .ssv files and the FMUs unpacked from a system file count against the
/// same limit, checked while inflating; each FMU's own unpacking against another.
#[test]
fn a_system_file_is_unpacked_within_the_limit_too() {
    let (root, tmp) = scratch_and_tmp("limits-ssp");
    let run = |ssp: &Path, extra: &[&str]| {
        let o = master_in(&root, &tmp, None)
            .arg("--ssp")
            .arg(ssp)
            .args(["--step", "0.1", "--stop", "0.1", "--quiet", "--out"])
            .arg(root.join("out.csv"))
            .args(extra)
            .output()
            .unwrap();
        (
            o.status.code().unwrap_or(-1),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        )
    };
    // A SystemStructure.ssd of 64 MiB that declares 200 bytes.
    let ssd_bomb = root.join("ssd-bomb.ssp");
    write_zip(
        &ssd_bomb,
        &[Entry::bomb(
            "SystemStructure.ssd",
            b"<?xml version=\"1.0\"?>",
            b' ',
            64 * MIB,
            200,
        )],
    );
    let (code, stderr) = run(&ssd_bomb, &["--unpack-limit", "4M"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("archive entry 'SystemStructure.ssd' inflates to more than 4194304 bytes")
            && stderr.contains(&ssd_bomb.display().to_string()),
        "{stderr}"
    );
    // An FMU of 3 MiB inside the .ssp, against a limit of 2 MiB.
    let inner_fmu = plant_with_a_3_mib_table(&root, "inner.fmu");
    let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" version="1.0" name="s">
  <ssd:System name="s">
    <ssd:Elements>
      <ssd:Component name="P" source="resources/inner.fmu" type="application/x-fmu-sharedlibrary"/>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;
    let ssp = root.join("nested.ssp");
    write_zip(
        &ssp,
        &[
            Entry::stored("SystemStructure.ssd", ssd.as_bytes()),
            Entry::stored("resources/inner.fmu", &std::fs::read(&inner_fmu).unwrap()),
        ],
    );
    let (code, stderr) = run(&ssp, &["--unpack-limit", "2M"]);
    assert_eq!(code, 1, "{stderr}");
    assert!(
        stderr.contains("archive entry 'resources/inner.fmu'")
            && stderr.contains("over the unpack limit of 2097152 bytes"),
        "{stderr}"
    );
    let (code, stderr) = run(&ssp, &["--unpack-limit", "16M"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(is_empty(&tmp), "the temporary directory was left behind");
}
