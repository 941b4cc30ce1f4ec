//! ASAM OpenCRG 1.x road files (`.crg`): the elevation along the reference line at a lateral
//! offset, as a [`LongitudinalProfile`] over u (docs/roads.md).
//!
//! The reader gives the heights the OpenCRG C library gives (as pycrg 2.2.0 builds it: C API
//! 2.0.1), in its order of steps:
//! 1. `load`: the header lines of the file, and of the file it references (`$ROAD_CRG_FILE`):
//!    the `$ROAD_CRG` keywords, the `$KD_DEFINITION` lines, the modifiers and options in force
//!    (the C library's rules for which file's block counts), and the bytes after `$$$$`;
//! 2. `channels`: the data form, the channels and the lateral positions of the long sections;
//! 3. `data`: the records, in the form the file uses (LRFI, LDFI, KRBI, KDBI);
//! 4. `surface`: the elevation grid, the reference line's slope and banking;
//! 5. `mods`: the modifiers (OpenCRG's defaults when the file has no `$ROAD_CRG_MODS`: NaNs
//!    filled from the neighbouring long section, z = 0 at u_start, v = 0) and the options that
//!    change z(u, v); what the reader cannot honour is refused with the file:line;
//! 6. `Surface::profile`: z at the track for every cross section.
//!
//! Elevation at (u, v) = z_ref(u) + banking(u)·v + the grid interpolated linearly across the
//! long sections, z_ref integrated from `reference_line_start_z` with the slope (record i's
//! slope is that of the segment ending there).

mod channels;
mod data;
mod load;
mod mods;
mod surface;

use super::ProfileError;
use crate::road::profile::LongitudinalProfile;
use surface::Surface;

/// Where the profile is taken across the road.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Track {
    /// One lateral offset v [m] (positive to the left).
    Offset(f64),
    /// The mean of the two wheel tracks at v = ±width/2 [m].
    Width(f64),
}

/// Reads a `.crg` file (see the module documentation); a file it references is read relative
/// to its directory.
pub fn read_crg(path: &std::path::Path, track: Track) -> Result<LongitudinalProfile, ProfileError> {
    profile_of(load::from_path(path)?, track)
}

/// Reads the bytes of a `.crg` file; `file` names it in errors. A file reference
/// (`$ROAD_CRG_FILE`) needs a directory and is refused here: use [`read_crg`].
pub fn from_crg_bytes(bytes: &[u8], file: &str, track: Track) -> Result<LongitudinalProfile, ProfileError> {
    profile_of(load::from_bytes(bytes, file)?, track)
}

fn profile_of(loaded: load::Loaded, track: Track) -> Result<LongitudinalProfile, ProfileError> {
    let road = load::Keywords::new(&loaded.road);
    let channels = channels::Channels::parse(&loaded)?;
    let lateral = channels.lateral(&road)?;
    let grid = surface::UGrid::new(&road, &loaded.data.at)?;
    let records = data::decode(&loaded.data, &channels, grid.records(&road)?)?;
    let mut surface = Surface::new(&road, &channels, lateral, grid, records, &loaded.data.at)?;
    let options = mods::Options::parse(&loaded.opts)?;
    mods::Modifiers::parse(&loaded.mods, &loaded.data.at)?.apply(&mut surface, &options)?;
    surface.profile(track, &options)
}

/// An error at `file:line` (or the file as a whole).
#[derive(Debug, Clone)]
struct At {
    file: String,
    line: Option<usize>,
}

impl At {
    fn new(file: &str, line: Option<usize>) -> At {
        At {
            file: file.to_string(),
            line,
        }
    }

    fn err(&self, message: impl Into<String>) -> ProfileError {
        ProfileError {
            file: self.file.clone(),
            line: self.line,
            message: message.into(),
        }
    }

    fn line(&self, line: usize) -> At {
        At::new(&self.file, Some(line))
    }
}

/// The first 40 characters of `s`, for messages.
fn trunc(s: &str) -> String {
    s.chars().take(40).collect()
}
