//! The archives: one `.fmu` per component and standard (one modelDescription.xml + the shared
//! library of every platform given, each under its platform folder), and `EcoWalker.ssp`, the SSP
//! 1.0 system that wires the controller to the plant. Archives are reproducible (fixed timestamps)
//! and written to a temporary name, then renamed, so a failed build never leaves a partial file.

use std::io::{Cursor, Write};
use std::path::{Path, PathBuf};

use quick_xml::Writer;
use quick_xml::events::{BytesDecl, Event};
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::description::{Standard, model_description};
use crate::platform::Platform;
use crate::variables::{Causality, Component};
use crate::{controller, plant};

/// Why packaging failed.
#[derive(Debug, thiserror::Error)]
pub enum PackageError {
    #[error(
        "cannot read the FMU shared library {path}: {source} (build it with `cargo build --release -p ecowalker-fmu`)"
    )]
    Library { path: PathBuf, source: std::io::Error },
    #[error("{path} is not a shared library for {platform} (its header says {found})")]
    WrongPlatform { path: PathBuf, platform: &'static str, found: String },
    #[error("two libraries given for {0}")]
    DuplicatePlatform(&'static str),
    #[error("no library given: an FMU needs at least one platform's binary")]
    NoLibrary,
    #[error("cannot write {path}: {source}")]
    Write { path: PathBuf, source: std::io::Error },
    #[error("zip: {0}")]
    Zip(#[from] zip::result::ZipError),
}

fn options(executable: bool) -> SimpleFileOptions {
    SimpleFileOptions::default()
        .compression_method(CompressionMethod::Deflated)
        .last_modified_time(DateTime::default())
        .unix_permissions(if executable { 0o755 } else { 0o644 })
}

/// A platform's build of the FMU library (the cdylib's bytes).
pub struct Library {
    pub platform: Platform,
    pub bytes: Vec<u8>,
}

impl Library {
    /// Reads a library file and checks that it is built for `platform`.
    pub fn read(platform: Platform, path: &Path) -> Result<Library, PackageError> {
        let bytes = std::fs::read(path).map_err(|source| PackageError::Library { path: path.to_path_buf(), source })?;
        Library::from_bytes(platform, bytes, path)
    }

    /// A library already in memory (the one built into the program); `path` names it in errors.
    pub fn from_bytes(platform: Platform, bytes: Vec<u8>, path: &Path) -> Result<Library, PackageError> {
        match Platform::of_library(&bytes) {
            Some(p) if p == platform => Ok(Library { platform, bytes }),
            other => Err(PackageError::WrongPlatform {
                path: path.to_path_buf(),
                platform: platform.name(),
                found: other.map_or("neither an ELF nor a PE library of ours".into(), |p| p.name().to_string()),
            }),
        }
    }
}

/// The bytes of `component`'s `.fmu` for `standard`, carrying each of `libraries` that the standard
/// has a platform folder for.
pub fn fmu_bytes(component: &Component, standard: Standard, libraries: &[Library]) -> Result<Vec<u8>, PackageError> {
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    zip.start_file("modelDescription.xml", options(false))?;
    zip.write_all(model_description(component, standard).as_bytes()).expect("in memory");
    for library in libraries {
        let Some(dir) = library.platform.dir(standard) else { continue };
        let lib = format!("binaries/{dir}/{}.{}", component.model_identifier, library.platform.extension());
        zip.start_file(lib, options(true))?;
        zip.write_all(&library.bytes).expect("in memory");
    }
    zip.start_file("documentation/index.html", options(false))?;
    zip.write_all(documentation(component).as_bytes()).expect("in memory");
    Ok(zip.finish()?.into_inner())
}

fn documentation(c: &Component) -> String {
    let mut rows = String::new();
    for v in &c.variables {
        rows.push_str(&format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            v.causality.name(),
            v.unit.unwrap_or(""),
            v.description.replace('<', "&lt;")
        ));
    }
    format!(
        "<!DOCTYPE html><html><head><meta charset=\"utf-8\"><title>{id}</title></head><body><h1>{id}</h1><p>{d}</p>\n<table><tr><th>name</th><th>causality</th><th>unit</th><th>description</th></tr>\n{rows}</table></body></html>\n",
        id = c.model_identifier,
        d = c.description
    )
}

/// The SSP archive: both FMI 2.0 FMUs as resources and the connections of the closed loop
/// (plant angles → controller inputs first, then controller currents → plant inputs, the order
/// in which a master must pass them for the controller's sample to see the current angles).
pub fn ssp_bytes(plant_fmu: &[u8], controller_fmu: &[u8]) -> Result<Vec<u8>, PackageError> {
    let plant_table = plant::Table::new();
    let controller_table = controller::Table::new();
    let ssd = system_structure(&plant_table.component, &controller_table.component);
    let mut zip = ZipWriter::new(Cursor::new(Vec::new()));
    zip.start_file("SystemStructure.ssd", options(false))?;
    zip.write_all(ssd.as_bytes()).expect("in memory");
    zip.start_file("resources/EcoWalkerPlant.fmu", options(false))?;
    zip.write_all(plant_fmu).expect("in memory");
    zip.start_file("resources/EcoWalkerController.fmu", options(false))?;
    zip.write_all(controller_fmu).expect("in memory");
    Ok(zip.finish()?.into_inner())
}

/// The connections of the closed loop: (from element, to element, variable name), in transfer order.
pub fn connections(plant: &Component, controller: &Component) -> Vec<(&'static str, &'static str, String)> {
    let mut out = Vec::new();
    for v in controller.variables.iter().filter(|v| v.causality == Causality::Input) {
        if plant.by_name(&v.name).is_some_and(|p| p.causality == Causality::Output) {
            out.push(("plant", "controller", v.name.clone()));
        }
    }
    for v in plant.variables.iter().filter(|v| v.causality == Causality::Input) {
        if controller.by_name(&v.name).is_some_and(|c| c.causality == Causality::Output) {
            out.push(("controller", "plant", v.name.clone()));
        }
    }
    out
}

fn system_structure(plant: &Component, controller: &Component) -> String {
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    let links = connections(plant, controller);
    let result: std::io::Result<()> = (|| {
        w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
        w.create_element("ssd:SystemStructureDescription")
            .with_attributes([
                ("xmlns:ssc", "http://ssp-standard.org/SSP1/SystemStructureCommon"),
                ("xmlns:ssd", "http://ssp-standard.org/SSP1/SystemStructureDescription"),
                ("version", "1.0"),
                ("name", "EcoWalker"),
            ])
            .write_inner_content(|w| {
                w.create_element("ssd:System").with_attribute(("name", "EcoWalker")).write_inner_content(|w| {
                    w.create_element("ssd:Elements").write_inner_content(|w| {
                        for (name, c) in [("controller", controller), ("plant", plant)] {
                            let source = format!("resources/{}.fmu", c.model_identifier);
                            w.create_element("ssd:Component")
                                .with_attributes([
                                    ("name", name),
                                    ("type", "application/x-fmu-sharedlibrary"),
                                    ("source", source.as_str()),
                                ])
                                .write_inner_content(|w| {
                                    w.create_element("ssd:Connectors").write_inner_content(|w| {
                                        for v in c.variables.iter().filter(|v| v.causality != Causality::Parameter) {
                                            let kind = v.causality.name();
                                            w.create_element("ssd:Connector")
                                                .with_attributes([("name", v.name.as_str()), ("kind", kind)])
                                                .write_inner_content(|w| {
                                                    let e = w.create_element("ssc:Real");
                                                    match v.unit {
                                                        Some(u) => e.with_attribute(("unit", u)).write_empty()?,
                                                        None => e.write_empty()?,
                                                    };
                                                    Ok(())
                                                })?;
                                        }
                                        Ok(())
                                    })?;
                                    Ok(())
                                })?;
                        }
                        Ok(())
                    })?;
                    w.create_element("ssd:Connections").write_inner_content(|w| {
                        for (from, to, name) in &links {
                            w.create_element("ssd:Connection")
                                .with_attributes([
                                    ("startElement", *from),
                                    ("startConnector", name.as_str()),
                                    ("endElement", *to),
                                    ("endConnector", name.as_str()),
                                ])
                                .write_empty()?;
                        }
                        Ok(())
                    })?;
                    Ok(())
                })?;
                w.create_element("ssd:DefaultExperiment")
                    .with_attributes([("startTime", "0"), ("stopTime", "10")])
                    .write_empty()?;
                Ok(())
            })?;
        Ok(())
    })();
    result.expect("writing XML to memory cannot fail");
    let mut text = String::from_utf8(w.into_inner()).expect("UTF-8");
    text.push('\n');
    text
}

pub(crate) fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), PackageError> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|source| PackageError::Write { path: dir.to_path_buf(), source })?;
    }
    ecowalker_io::atomic::write_bytes(path, bytes).map_err(|e| PackageError::Write { path: e.path, source: e.source })
}

/// The four FMUs and the SSP, each carrying the libraries given (one per platform), in memory:
/// each archive's path relative to the output folder and its bytes.
pub fn archives(libraries: Vec<Library>) -> Result<Vec<(PathBuf, Vec<u8>)>, PackageError> {
    if libraries.is_empty() {
        return Err(PackageError::NoLibrary);
    }
    let mut lib: Vec<Library> = Vec::new();
    for library in libraries {
        if lib.iter().any(|l| l.platform == library.platform) {
            return Err(PackageError::DuplicatePlatform(library.platform.name()));
        }
        lib.push(library);
    }
    lib.sort_by_key(|l| l.platform);
    let mut files = Vec::new();
    let mut fmi2 = Vec::new();
    for component in crate::components() {
        for standard in Standard::BOTH {
            let bytes = fmu_bytes(&component, standard, &lib)?;
            let path = Path::new(standard.dir()).join(format!("{}.fmu", component.model_identifier));
            if standard == Standard::Fmi2 {
                fmi2.push(files.len());
            }
            files.push((path, bytes));
        }
    }
    let ssp = ssp_bytes(&files[fmi2[0]].1, &files[fmi2[1]].1)?;
    files.push((PathBuf::from("EcoWalker.ssp"), ssp));
    Ok(files)
}

/// Writes [`archives`] under `out_dir`; returns the paths written.
pub fn build_all(libraries: Vec<Library>, out_dir: &Path) -> Result<Vec<PathBuf>, PackageError> {
    archives(libraries)?
        .into_iter()
        .map(|(relative, bytes)| {
            let path = out_dir.join(relative);
            write_atomic(&path, &bytes).map(|()| path)
        })
        .collect()
}
