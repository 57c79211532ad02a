//! The human reference the tables, the viewer and `tune` compare a walk with (docs/human.md): where
//! its data are, and whether to use it.

use std::path::PathBuf;

use anyhow::Result;
use ecowalker_io::{human_data, human_fetch};
use ecowalker_model::human::HumanReference;

#[derive(clap::Args, Debug, Clone)]
pub struct HumanArgs {
    /// The human reference walk's raw data (GaitAnalysisToolKit's rawdata.txt). Default: the copy
    /// in the per-user data folder ($ECOWALKER_DATA_DIR, else ~/.local/share/ecowalker), fetched
    /// from PyPI with pip on first use; when it cannot be fetched (offline) the comparison is left
    /// out with a one-line note. A file named here must exist.
    #[arg(long, value_name = "RAWDATA_TXT")]
    pub human_data: Option<PathBuf>,
    /// The human subject's body mass, kg (the toolkit's subject: 67.2 kg).
    #[arg(long, default_value_t = human_data::TOOLKIT_SUBJECT_MASS_KG)]
    pub human_body_mass_kg: f64,
    /// Leave the human reference out (no gray curves, no human-likeness).
    #[arg(long, conflicts_with = "human_data")]
    pub no_human: bool,
}

/// What became of the human reference.
pub enum Human {
    Loaded(Box<HumanReference>),
    /// Not asked for (`--no-human`).
    Off,
    /// The default data are not there: why, for a note.
    Missing(String),
}

impl Human {
    pub fn reference(&self) -> Option<&HumanReference> {
        match self {
            Human::Loaded(r) => Some(r),
            _ => None,
        }
    }
}

impl HumanArgs {
    /// Loads the reference: an error for a named file that cannot be read or analysed, `Missing`
    /// when the default file is not there.
    pub fn load(&self) -> Result<Human> {
        if self.no_human {
            return Ok(Human::Off);
        }
        let path = match &self.human_data {
            Some(p) => p.clone(),
            None => match fetched_reference() {
                Ok(p) => p,
                Err(e) => return Ok(Human::Missing(format!("left out: {e}"))),
            },
        };
        Ok(Human::Loaded(Box::new(human_data::load_reference(
            &path,
            self.human_body_mass_kg,
            ecowalker_model::human::CUTOFF_HZ,
        )?)))
    }

    /// Loads the reference, which must be there (for `tune --objective human-likeness`).
    pub fn require(&self) -> Result<HumanReference> {
        match self.load()? {
            Human::Loaded(r) => Ok(*r),
            Human::Off => Err(crate::bad_input!("the human reference is needed here; drop --no-human")),
            Human::Missing(why) => Err(crate::bad_input!("{why}")),
        }
    }
}

/// The human reference's raw data in the per-user data folder, fetched first when it is not there
/// (saying so on stderr, as the download takes a few seconds once).
pub fn fetched_reference() -> Result<PathBuf, human_fetch::FetchError> {
    human_fetch::ensure(|dir| {
        eprintln!(
            "fetching the human reference walk (GaitAnalysisToolKit 0.2.0, from PyPI with pip) into {}",
            dir.display()
        )
    })
}
