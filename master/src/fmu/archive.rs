//! Opening an .fmu: only what the master needs is extracted (modelDescription.xml, this
//! platform's binary and resources/), never documentation/, sources/ or the binaries of other
//! platforms, which would dominate the start-up time.

use std::fs::File;
use std::io::{BufReader, Read};
use std::path::{Component, Path};

use anyhow::{Context, Result};
use fmi::fmi2::import::Fmi2Import;
use fmi::traits::FmiImport;

use super::cache;

pub(crate) type Archive = zip::ZipArchive<BufReader<File>>;

/// Read the archive, parse its modelDescription.xml with the `fmi` crate and extract the shared
/// library the crate will load (its own platform-folder rule, through the binary cache when
/// there is one) and the resources.
pub fn open(path: &Path) -> Result<Fmi2Import> {
    open_with_cache(path, cache::default_dir().as_deref())
}

pub fn open_with_cache(path: &Path, cache_dir: Option<&Path>) -> Result<Fmi2Import> {
    let file = File::open(path).with_context(|| format!("cannot open {}", path.display()))?;
    let mut zip = zip::ZipArchive::new(BufReader::new(file)).context("not a zip archive")?;
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .context("the archive has no modelDescription.xml")?
        .read_to_string(&mut xml)
        .context("cannot read modelDescription.xml")?;
    let dir = tempfile::Builder::new()
        .prefix("cosim-master")
        .tempdir()
        .context("cannot create a temporary directory")?;
    let import = Fmi2Import::new(dir, &xml).context("cannot parse modelDescription.xml")?;
    if let Some(cs) = &import.model_description().co_simulation {
        let library = import.shared_lib_path(&cs.model_identifier)?;
        let name = zip_name(&library);
        let target = import.archive_path().join(&library);
        // Any trouble with the cache (read-only home, full disk): extract as without one.
        let cached = cache_dir.is_some_and(|dir| {
            cache::place(&mut zip, &name, &target, dir).unwrap_or_else(|_| {
                let _ = std::fs::remove_file(&target);
                false
            })
        });
        if !cached {
            extract(&mut zip, &name, import.archive_path())?;
        }
    }
    let resources: Vec<String> = zip
        .file_names()
        .filter(|n| n.starts_with("resources/") && !n.ends_with('/'))
        .map(str::to_owned)
        .collect();
    for name in resources {
        extract(&mut zip, &name, import.archive_path())?;
    }
    Ok(import)
}

/// A relative path as a zip entry name ('/' separators whatever the platform).
fn zip_name(path: &Path) -> String {
    let parts: Vec<_> = path.iter().map(|p| p.to_string_lossy()).collect();
    parts.join("/")
}

/// Extract one entry under `root`; an entry that is missing is left to the caller (the library
/// loader, `--ssp`) to report, one whose name leaves `root` is refused.
pub(crate) fn extract(zip: &mut Archive, name: &str, root: &Path) -> Result<()> {
    let Ok(mut entry) = zip.by_name(name) else {
        return Ok(());
    };
    let relative = entry
        .enclosed_name()
        .filter(|p| p.components().all(|c| matches!(c, Component::Normal(_))))
        .with_context(|| format!("archive entry '{name}' leaves the FMU's directory"))?;
    let target = root.join(relative);
    if let Some(parent) = target.parent() {
        std::fs::create_dir_all(parent)?;
    }
    let mut out =
        File::create(&target).with_context(|| format!("cannot create {}", target.display()))?;
    std::io::copy(&mut entry, &mut out).with_context(|| format!("cannot extract {name}"))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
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
        let import = open_with_cache(&path, None).unwrap();
        let mut expected = vec![library, "resources/table.txt".to_owned()];
        expected.sort();
        assert_eq!(files_under(import.archive_path()), expected);
        std::fs::remove_file(path).unwrap();
    }

    #[test]
    fn an_entry_leaving_the_directory_is_refused() {
        let path = archive(
            "escape",
            &[
                ("modelDescription.xml", XML),
                ("resources/../../escaped.txt", "x"),
            ],
        );
        let err = format!("{:#}", open_with_cache(&path, None).unwrap_err());
        assert!(err.contains("leaves the FMU's directory"), "{err}");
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
        let read = |import: &Fmi2Import| {
            let p = import.archive_path().join(&library);
            (
                std::fs::read_to_string(&p).unwrap(),
                std::fs::canonicalize(&p).unwrap(),
            )
        };
        let a = open_with_cache(&first, Some(cache.path())).unwrap();
        let (text, entry) = read(&a);
        assert_eq!(text, "build 1");
        assert!(
            entry.starts_with(std::fs::canonicalize(cache.path()).unwrap()),
            "{entry:?}"
        );
        let b = open_with_cache(&first, Some(cache.path())).unwrap();
        assert_eq!(
            read(&b),
            (text, entry.clone()),
            "the same bytes reuse the entry"
        );
        let second = archive(
            "cache-2",
            &[("modelDescription.xml", XML), (&name, "build 2")],
        );
        let c = open_with_cache(&second, Some(cache.path())).unwrap();
        let (text, other) = read(&c);
        assert_eq!(text, "build 2");
        assert_ne!(other, entry, "other bytes, other entry");
        assert_eq!(std::fs::read_dir(cache.path()).unwrap().count(), 2);
        for p in [first, second] {
            std::fs::remove_file(p).unwrap();
        }
    }
}
