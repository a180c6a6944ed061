//! Opening an .fmu: only what the master needs is extracted (modelDescription.xml, this
//! platform's binary and resources/), never documentation/, sources/ or the binaries of other
//! platforms, which would dominate the start-up time.
//!
//! Every name taken from the archive is checked before any file is written ([`names`]): the
//! modelIdentifier, which names the library, must be one safe path component, and each
//! resources/ entry a relative path of plain components; symbolic-link entries are refused.
//! Files are created only under a fresh temporary directory of the master's own (or in its
//! cache), never over an existing file or through a link. What is inflated is counted as it
//! is inflated ([`limits`]).

use std::fs::{File, OpenOptions};
use std::io::{BufReader, Write};
use std::path::{Path, PathBuf};

use anyhow::{bail, Context, Result};
use fmi::fmi2::import::Fmi2Import;
use fmi::schema::minimal::MinModelDescription;
use fmi::schema::traits::FmiModelDescription;
use fmi::traits::FmiImport;

use super::cache::{self, Trouble};
use super::md3::{self, Md3};
use super::names;
use crate::limits::{Budget, InflateError};

pub(crate) type Archive = zip::ZipArchive<BufReader<File>>;

/// An opened archive, by the fmiVersion of its modelDescription.xml.
#[derive(Debug)]
pub enum Import {
    V2(Box<Fmi2Import>),
    V3(Fmi3Archive),
}

/// An extracted FMI 3.0 archive: its directory and the master's reading of its model
/// description ([`md3`]; the `fmi` crate is used for the binding only).
#[derive(Debug)]
pub struct Fmi3Archive {
    dir: tempfile::TempDir,
    pub md: Md3,
}

impl Fmi3Archive {
    pub fn archive_path(&self) -> &Path {
        self.dir.path()
    }

    /// `binaries/<arch>-<os>/<id>.so`: FMI 3.0's platform tuple (the `fmi` crate's table).
    pub fn shared_lib_path(&self, mid: &str) -> Result<PathBuf> {
        use std::env::consts::{ARCH, DLL_SUFFIX, OS};
        let folder = fmi::fmi3::platform_folder(OS, ARCH)?;
        Ok(PathBuf::from("binaries")
            .join(folder)
            .join(format!("{mid}{DLL_SUFFIX}")))
    }
}

impl Import {
    /// The directory the archive is extracted to.
    pub fn archive_path(&self) -> &Path {
        match self {
            Import::V2(i) => i.archive_path(),
            Import::V3(i) => i.archive_path(),
        }
    }

    /// The co-simulation modelIdentifier, if the FMU declares co-simulation.
    fn cs_model_identifier(&self) -> Option<&str> {
        match self {
            Import::V2(i) => i
                .model_description()
                .co_simulation
                .as_ref()
                .map(|c| c.model_identifier.as_str()),
            Import::V3(i) => {
                i.md.co_simulation
                    .as_ref()
                    .map(|c| c.model_identifier.as_str())
            }
        }
    }

    /// The library's path in the archive: `binaries/linux64/<id>.so` (FMI 2.0) or
    /// `binaries/x86_64-linux/<id>.so` (FMI 3.0), the `fmi` crate's rule of each version.
    fn shared_lib_path(&self, mid: &str) -> Result<PathBuf> {
        Ok(match self {
            Import::V2(i) => i.shared_lib_path(mid)?,
            Import::V3(i) => i.shared_lib_path(mid)?,
        })
    }
}

/// The major FMI version of a modelDescription.xml: 2 or 3, anything else refused.
pub fn fmi_major(xml: &str) -> Result<u8> {
    let md = MinModelDescription::deserialize(xml)
        .context("cannot parse modelDescription.xml (no fmiVersion or modelName)")?;
    let v = md.fmi_version.trim();
    match v.split('.').next() {
        Some("2") if v.starts_with("2.") => Ok(2),
        Some("3") if v.starts_with("3.") => Ok(3),
        _ => bail!(
            "fmiVersion is '{}', this master handles FMI 2.0 and FMI 3.0",
            md.fmi_version.escape_debug()
        ),
    }
}

/// Read the archive, parse its modelDescription.xml with the `fmi` crate and extract the shared
/// library the crate will load (its own platform-folder rule, through the binary cache when
/// there is one) and the resources, inflating at most `unpack_limit` bytes in all.
pub fn open(path: &Path, unpack_limit: u64) -> Result<Import> {
    open_with_cache(path, cache::default_dir().as_deref(), unpack_limit)
}

pub fn open_with_cache(path: &Path, cache_dir: Option<&Path>, unpack_limit: u64) -> Result<Import> {
    let file = File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let mut zip = zip::ZipArchive::new(BufReader::new(file)).context("not a zip archive")?;
    if let Some(name) = zip.file_names().find(|n| names::leads_out(n)) {
        bail!("archive entry '{name}' leaves the FMU's directory (absolute or with '..'): the archive is refused");
    }
    let mut budget = Budget::new(unpack_limit);
    let xml = model_description(&mut zip, &mut budget)?;
    let resources = resources(&mut zip, &mut budget)?;
    let temp =
        std::path::absolute(std::env::temp_dir()).context("cannot find the temporary directory")?;
    let dir = tempfile::Builder::new()
        .prefix("cosim-master")
        .tempdir_in(&temp)
        .with_context(|| format!("cannot create a temporary directory in {}", temp.display()))?;
    let import = match fmi_major(&xml)? {
        2 => Import::V2(Box::new(
            Fmi2Import::new(dir, &xml).context("cannot parse modelDescription.xml")?,
        )),
        _ => Import::V3(Fmi3Archive {
            md: md3::parse(&xml).context("cannot parse modelDescription.xml")?,
            dir,
        }),
    };
    if let Some(mid) = import.cs_model_identifier() {
        names::check_model_identifier(mid)?;
        let library = import.shared_lib_path(mid)?;
        let name = zip_name(&library);
        if names::entry_path(&name).as_deref() != Some(library.as_path()) {
            bail!(
                "the library path '{name}' of modelIdentifier '{mid}' leaves the FMU's directory"
            );
        }
        let index = zip.index_for_name(&name).with_context(|| {
            format!("the archive has no {name} (the binary of {mid} for this platform)")
        })?;
        if entry_is_link(&mut zip, index)? {
            bail!("archive entry '{name}' is a symbolic link (refused)");
        }
        budget.file(&name)?;
        let target = import.archive_path().join(&library);
        let cached = match cache_dir {
            None => false,
            Some(dir) => match cache::place(&mut zip, index, &target, dir, &mut budget) {
                Ok(()) => true,
                Err(Trouble::Refused(e)) => return Err(e),
                Err(Trouble::Unusable(why)) => {
                    warn_once(&why);
                    // Whatever the cache left there is in our own directory.
                    if std::fs::symlink_metadata(&target).is_ok() {
                        std::fs::remove_file(&target)
                            .with_context(|| format!("cannot remove {}", target.display()))?;
                    }
                    false
                }
            },
        };
        if !cached {
            inflate_to(
                &mut zip,
                index,
                &name,
                &library,
                import.archive_path(),
                &mut budget,
            )?;
        }
    }
    for (index, name, relative) in resources {
        inflate_to(
            &mut zip,
            index,
            &name,
            &relative,
            import.archive_path(),
            &mut budget,
        )?;
    }
    Ok(import)
}

/// A cache that cannot be used is said once a run, not once an FMU.
fn warn_once(why: &str) {
    static WARNED: std::sync::Once = std::sync::Once::new();
    WARNED.call_once(|| eprintln!("warning: binary cache not used: {why}"));
}

/// modelDescription.xml, read into memory within the budget.
fn model_description(zip: &mut Archive, budget: &mut Budget) -> Result<String> {
    let name = "modelDescription.xml";
    if zip.index_for_name(name).is_none() {
        bail!("the archive has no {name}");
    }
    read_text(zip, name, budget)
}

/// Entry `name`, a UTF-8 text, read into memory within the budget (the bytes are counted as
/// they are inflated, whatever size the entry declares).
pub(crate) fn read_text(zip: &mut Archive, name: &str, budget: &mut Budget) -> Result<String> {
    let mut entry = zip
        .by_name(name)
        .with_context(|| format!("{name}: no such entry in the archive"))?;
    let declared = entry.size();
    let mut bytes = Vec::new();
    budget
        .inflate(name, declared, &mut entry, |chunk| {
            bytes.extend_from_slice(chunk);
            Ok(())
        })
        .map_err(|e| match e {
            InflateError::Archive(e) => e,
            InflateError::Write(e) => anyhow::Error::new(e),
        })?;
    String::from_utf8(bytes).with_context(|| format!("{name} is not UTF-8"))
}

/// The resources/ entries to extract, every name checked: (index, name, relative path).
fn resources(zip: &mut Archive, budget: &mut Budget) -> Result<Vec<(usize, String, PathBuf)>> {
    let mut out = Vec::new();
    let mut declared = 0u64;
    for index in 0..zip.len() {
        let entry = zip.by_index_raw(index)?;
        let name = entry.name();
        if !name.starts_with("resources/") || name.ends_with('/') {
            continue;
        }
        let relative = plain_path(name, entry.is_symlink())?;
        budget.file(name)?;
        // Refuse up front what declares too much; what lies is caught while inflating.
        declared = declared.saturating_add(entry.size());
        budget.fits(name, entry.size(), declared)?;
        out.push((index, name.to_owned(), relative));
    }
    Ok(out)
}

fn entry_is_link(zip: &mut Archive, index: usize) -> Result<bool> {
    Ok(zip.by_index_raw(index)?.is_symlink())
}

/// The relative path entry `name` is extracted to, or why it is refused.
fn plain_path(name: &str, is_link: bool) -> Result<PathBuf> {
    let relative = names::entry_path(name).with_context(|| {
        format!(
            "archive entry '{}' leaves the FMU's directory (an absolute path, or an empty, '.' \
             or '..' component, or one with '\\', ':' or NUL)",
            name.escape_debug()
        )
    })?;
    if is_link {
        bail!(
            "archive entry '{name}' is a symbolic link (refused: it could lead out of the FMU's \
             directory)"
        );
    }
    Ok(relative)
}

/// Extract entry `name` of an archive (an FMU inside an .ssp) under `root`, by the rules of
/// resources/ entries and within the default unpack limit; a missing entry is left to the
/// caller to report.
pub(crate) fn extract(
    zip: &mut Archive,
    name: &str,
    root: &Path,
    budget: &mut Budget,
) -> Result<()> {
    let Some(index) = zip.index_for_name(name) else {
        return Ok(());
    };
    let relative = plain_path(name, entry_is_link(zip, index)?)?;
    budget.file(name)?;
    inflate_to(zip, index, name, &relative, root, budget)
}

/// A relative path as a zip entry name ('/' separators whatever the platform).
fn zip_name(path: &Path) -> String {
    let parts: Vec<_> = path.iter().map(|p| p.to_string_lossy()).collect();
    parts.join("/")
}

/// Inflate entry `index` (`name`, checked: `relative` has only plain components) to
/// `root/relative`, a file that must not exist yet.
fn inflate_to(
    zip: &mut Archive,
    index: usize,
    name: &str,
    relative: &Path,
    root: &Path,
    budget: &mut Budget,
) -> Result<()> {
    let target = root.join(relative);
    if let Some(parent) = target.parent() {
        std::fs::create_dir_all(parent)
            .with_context(|| format!("cannot create the directory of archive entry '{name}'"))?;
    }
    // create_new: never over an existing file, never through a link.
    let mut out = OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&target)
        .with_context(|| {
            format!(
                "cannot create {} for archive entry '{name}'",
                target.display()
            )
        })?;
    let mut entry = zip.by_index(index)?;
    let declared = entry.size();
    budget
        .inflate(name, declared, &mut entry, |chunk| out.write_all(chunk))
        .map_err(|e| match e {
            InflateError::Archive(e) => e,
            InflateError::Write(e) => {
                anyhow::Error::new(e).context(format!("cannot write {}", target.display()))
            }
        })?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::limits::DEFAULT_UNPACK_LIMIT;
    use std::io::Write;
    use zip::write::SimpleFileOptions;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="m" guid="{g}" variableNamingConvention="flat" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="exact"><Real start="1"/></ScalarVariable>
  </ModelVariables>
  <ModelStructure><Outputs><Unknown index="1" dependencies=""/></Outputs></ModelStructure>
</fmiModelDescription>
"#;

    fn archive(name: &str, entries: &[(&str, &str)]) -> std::path::PathBuf {
        let path =
            std::env::temp_dir().join(format!("cosim-archive-{}-{name}.fmu", std::process::id()));
        let mut zip = zip::ZipWriter::new(File::create(&path).unwrap());
        for (entry, text) in entries {
            zip.start_file(*entry, SimpleFileOptions::default())
                .unwrap();
            zip.write_all(text.as_bytes()).unwrap();
        }
        zip.finish().unwrap();
        path
    }

    fn files_under(root: &Path) -> Vec<String> {
        let mut out = Vec::new();
        let mut stack = vec![root.to_path_buf()];
        while let Some(dir) = stack.pop() {
            for e in std::fs::read_dir(dir).unwrap() {
                let p = e.unwrap().path();
                if p.is_dir() {
                    stack.push(p);
                } else {
                    out.push(zip_name(p.strip_prefix(root).unwrap()));
                }
            }
        }
        out.sort();
        out
    }

    #[test]
    fn only_this_platforms_binary_and_the_resources_are_extracted() {
        let here = Fmi2Import::new(tempfile::tempdir().unwrap(), XML).unwrap();
        let library = zip_name(&here.shared_lib_path("M").unwrap());
        let path = archive(
            "selective",
            &[
                ("modelDescription.xml", XML),
                (&library, "this platform"),
                ("binaries/win64/M.dll", "other"),
                ("binaries/darwin64/M.dylib", "other"),
                ("binaries/aarch64-linux/M.so", "other"),
                ("documentation/index.html", "docs"),
                ("sources/m.c", "src"),
                ("resources/table.txt", "1 2 3"),
            ],
        );
        let import = open_with_cache(&path, None, DEFAULT_UNPACK_LIMIT).unwrap();
        let mut expected = vec![library, "resources/table.txt".to_owned()];
        expected.sort();
        assert_eq!(files_under(import.archive_path()), expected);
        std::fs::remove_file(path).unwrap();
    }

    const XML3: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{g}">
  <CoSimulation modelIdentifier="M"/>
  <ModelVariables>
    <Float64 name="x" valueReference="0" causality="output" variability="continuous" initial="exact" start="1"/>
  </ModelVariables>
  <ModelStructure><Output valueReference="0"/></ModelStructure>
</fmiModelDescription>
"#;

    #[test]
    fn fmi3_takes_its_binary_from_the_platform_tuple_folder() {
        let path = archive(
            "selective3",
            &[
                ("modelDescription.xml", XML3),
                ("binaries/x86_64-linux/M.so", "this platform"),
                ("binaries/linux64/M.so", "FMI 2.0's folder"),
                ("binaries/aarch64-linux/M.so", "other"),
                ("documentation/index.html", "docs"),
                ("resources/table.txt", "1 2 3"),
            ],
        );
        let import = open_with_cache(&path, None, DEFAULT_UNPACK_LIMIT).unwrap();
        assert!(matches!(import, Import::V3(_)), "{import:?}");
        assert_eq!(
            files_under(import.archive_path()),
            ["binaries/x86_64-linux/M.so", "resources/table.txt"]
        );
        let text =
            std::fs::read_to_string(import.archive_path().join("binaries/x86_64-linux/M.so"));
        assert_eq!(text.unwrap(), "this platform");
        std::fs::remove_file(path).unwrap();
        // Without it: refused by name, not taken from FMI 2.0's folder.
        let path = archive(
            "missing3",
            &[
                ("modelDescription.xml", XML3),
                ("binaries/linux64/M.so", "2.0"),
            ],
        );
        let err = format!(
            "{:#}",
            open_with_cache(&path, None, DEFAULT_UNPACK_LIMIT).unwrap_err()
        );
        assert!(
            err.contains("the archive has no binaries/x86_64-linux/M.so"),
            "{err}"
        );
        std::fs::remove_file(path).unwrap();
    }

    #[test]
    fn only_fmi_2_and_3_are_opened() {
        assert_eq!(fmi_major(XML).unwrap(), 2);
        assert_eq!(fmi_major(XML3).unwrap(), 3);
        for v in ["1.0", "4.0", "3", "30.0", ""] {
            let xml = XML3.replace("fmiVersion=\"3.0\"", &format!("fmiVersion=\"{v}\""));
            let e = fmi_major(&xml).unwrap_err().to_string();
            assert_eq!(
                e,
                format!("fmiVersion is '{v}', this master handles FMI 2.0 and FMI 3.0")
            );
            let path = archive("version", &[("modelDescription.xml", &xml)]);
            let e = format!(
                "{:#}",
                open_with_cache(&path, None, DEFAULT_UNPACK_LIMIT).unwrap_err()
            );
            assert!(e.contains("this master handles FMI 2.0 and FMI 3.0"), "{e}");
            std::fs::remove_file(path).unwrap();
        }
    }

    #[test]
    fn an_entry_leaving_the_directory_is_refused() {
        let cases = [
            (
                "escape",
                "resources/../../escaped.txt",
                "leaves the FMU's directory",
            ),
            // Also where the master would never extract it.
            (
                "escape-doc",
                "documentation/../../../escaped.txt",
                "archive entry 'documentation/../../../escaped.txt' leaves the FMU's directory",
            ),
        ];
        for (tag, entry, message) in cases {
            for xml in [XML, XML3] {
                let path = archive(tag, &[("modelDescription.xml", xml), (entry, "x")]);
                let err = format!(
                    "{:#}",
                    open_with_cache(&path, None, DEFAULT_UNPACK_LIMIT).unwrap_err()
                );
                assert!(err.contains(message), "{err}");
                std::fs::remove_file(path).unwrap();
            }
        }
    }

    #[test]
    fn an_entry_of_another_archive_is_extracted_by_the_same_rules() {
        let path = archive(
            "nested",
            &[("fmus/a.fmu", "zip"), ("../up.fmu", "x"), ("/abs.fmu", "x")],
        );
        let mut zip = zip::ZipArchive::new(BufReader::new(File::open(&path).unwrap())).unwrap();
        let root = tempfile::tempdir().unwrap();
        let mut budget = Budget::new(1 << 20);
        let mut extract =
            |zip: &mut Archive, name: &str, root: &Path| extract(zip, name, root, &mut budget);
        extract(&mut zip, "fmus/a.fmu", root.path()).unwrap();
        assert_eq!(files_under(root.path()), ["fmus/a.fmu"]);
        extract(&mut zip, "missing.fmu", root.path()).unwrap();
        for bad in ["../up.fmu", "/abs.fmu"] {
            let e = format!("{:#}", extract(&mut zip, bad, root.path()).unwrap_err());
            assert!(
                e.contains(&format!("archive entry '{bad}' leaves the FMU's directory")),
                "{e}"
            );
        }
        // Twice: never over the file already there.
        let e = format!(
            "{:#}",
            extract(&mut zip, "fmus/a.fmu", root.path()).unwrap_err()
        );
        assert!(e.contains("cannot create"), "{e}");
        assert_eq!(files_under(root.path()), ["fmus/a.fmu"]);
        std::fs::remove_file(path).unwrap();
    }

    #[test]
    fn the_binary_comes_from_the_cache_and_a_rebuilt_one_gets_its_own_entry() {
        let here = Fmi2Import::new(tempfile::tempdir().unwrap(), XML).unwrap();
        let library = here.shared_lib_path("M").unwrap();
        let name = zip_name(&library);
        let cache = tempfile::tempdir().unwrap();
        let first = archive(
            "cache-1",
            &[("modelDescription.xml", XML), (&name, "build 1")],
        );
        let read = |import: &Import| {
            let p = import.archive_path().join(&library);
            (
                std::fs::read_to_string(&p).unwrap(),
                std::fs::canonicalize(&p).unwrap(),
            )
        };
        let a = open_with_cache(&first, Some(cache.path()), DEFAULT_UNPACK_LIMIT).unwrap();
        let (text, entry) = read(&a);
        assert_eq!(text, "build 1");
        assert!(
            entry.starts_with(std::fs::canonicalize(cache.path()).unwrap()),
            "{entry:?}"
        );
        let b = open_with_cache(&first, Some(cache.path()), DEFAULT_UNPACK_LIMIT).unwrap();
        assert_eq!(
            read(&b),
            (text, entry.clone()),
            "the same bytes reuse the entry"
        );
        let second = archive(
            "cache-2",
            &[("modelDescription.xml", XML), (&name, "build 2")],
        );
        let c = open_with_cache(&second, Some(cache.path()), DEFAULT_UNPACK_LIMIT).unwrap();
        let (text, other) = read(&c);
        assert_eq!(text, "build 2");
        assert_ne!(other, entry, "other bytes, other entry");
        assert_eq!(std::fs::read_dir(cache.path()).unwrap().count(), 2);
        for p in [first, second] {
            std::fs::remove_file(p).unwrap();
        }
    }
}
