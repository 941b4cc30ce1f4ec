//! Every file the crate and the CLI write is written as `NAME.partial`, flushed and synced, and
//! renamed to `NAME` when complete: a failed write never leaves a half-written file under the
//! requested name, nor destroys an earlier one, and the partial file is removed on any error.
//!
//! [`atomic_write`] is the one-file case; [`stage`] and [`Staged::commit`] are its two halves,
//! for a caller that writes several files and renames them only when all are complete.

use std::fs::File;
use std::io::{self, BufWriter};
use std::path::{Path, PathBuf};

/// The buffer between the content and the file.
const BUFFER_BYTES: usize = 1 << 20;

/// Why an atomic write failed; nothing is left under `NAME.partial`.
#[derive(Debug)]
pub enum AtomicError<E> {
    /// Creating, writing, flushing or syncing `NAME.partial` failed.
    Write(io::Error),
    /// The rename of the complete `NAME.partial` to `NAME` failed.
    Rename(io::Error),
    /// The content's own error, as the writing closure returned it.
    Content(E),
}

impl<E> AtomicError<E> {
    /// The content's error as it is, a file error converted by `io`.
    pub fn into_error(self, io: impl FnOnce(io::Error) -> E) -> E {
        match self {
            AtomicError::Write(e) | AtomicError::Rename(e) => io(e),
            AtomicError::Content(e) => e,
        }
    }
}

/// `path` with `.partial` appended: where a file is written before the rename.
pub fn partial_path(path: &Path) -> PathBuf {
    let mut p = path.as_os_str().to_owned();
    p.push(".partial");
    PathBuf::from(p)
}

/// A complete, synced `NAME.partial`, not yet renamed. Dropped without [`Staged::commit`], it
/// is removed.
#[derive(Debug)]
pub struct Staged {
    partial: PathBuf,
    path: PathBuf,
    committed: bool,
}

impl Staged {
    /// The file it becomes.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Renames `NAME.partial` to `NAME` (replacing an earlier file); on error the partial file
    /// is removed.
    pub fn commit(mut self) -> io::Result<()> {
        std::fs::rename(&self.partial, &self.path)?;
        self.committed = true;
        Ok(())
    }
}

impl Drop for Staged {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_file(&self.partial);
        }
    }
}

/// Writes `content` into `path.partial` through a buffer, flushes and syncs it; the rename is
/// the returned [`Staged`]'s.
pub fn stage<E>(
    path: &Path,
    content: impl FnOnce(&mut BufWriter<File>) -> Result<(), E>,
) -> Result<Staged, AtomicError<E>> {
    let partial = partial_path(path);
    let file = File::create(&partial).map_err(AtomicError::Write)?;
    // From here on an error drops `staged` (after the file is closed), removing the partial.
    let staged = Staged {
        partial,
        path: path.to_path_buf(),
        committed: false,
    };
    let mut w = BufWriter::with_capacity(BUFFER_BYTES, file);
    content(&mut w).map_err(AtomicError::Content)?;
    let file = w.into_inner().map_err(|e| AtomicError::Write(e.into_error()))?;
    file.sync_all().map_err(AtomicError::Write)?;
    drop(file);
    Ok(staged)
}

/// Writes `content` to `path` atomically: into `path.partial`, synced, then renamed.
pub fn atomic_write<E>(
    path: &Path,
    content: impl FnOnce(&mut BufWriter<File>) -> Result<(), E>,
) -> Result<(), AtomicError<E>> {
    stage(path, content)?.commit().map_err(AtomicError::Rename)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn dir(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("kingpin_atomic_{name}_{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn a_complete_write_replaces_the_file_and_leaves_no_partial() {
        let d = dir("ok");
        let path = d.join("out.txt");
        std::fs::write(&path, "old").unwrap();
        atomic_write(&path, |w| w.write_all(b"new")).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), b"new");
        assert!(!partial_path(&path).exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_failed_content_keeps_the_old_file_and_removes_the_partial() {
        let d = dir("content");
        let path = d.join("out.txt");
        std::fs::write(&path, "old").unwrap();
        let e = atomic_write(&path, |w| {
            w.write_all(&[b'x'; 3 * BUFFER_BYTES]).unwrap();
            Err("refused")
        })
        .unwrap_err();
        assert!(matches!(e, AtomicError::Content("refused")), "{e:?}");
        assert_eq!(std::fs::read(&path).unwrap(), b"old");
        assert!(!partial_path(&path).exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_failed_rename_removes_the_partial() {
        let d = dir("rename");
        // A non-empty directory under the name: the rename over it fails.
        let path = d.join("taken");
        std::fs::create_dir(&path).unwrap();
        std::fs::write(path.join("inside"), "x").unwrap();
        let e = atomic_write(&path, |w| w.write_all(b"new")).unwrap_err();
        assert!(matches!(e, AtomicError::Rename(_)), "{e:?}");
        assert!(!partial_path(&path).exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_staged_file_dropped_uncommitted_is_removed() {
        let d = dir("staged");
        let path = d.join("out.txt");
        let s = stage(&path, |w| w.write_all(b"new")).unwrap();
        assert_eq!(std::fs::read(partial_path(&path)).unwrap(), b"new");
        drop(s);
        assert!(!partial_path(&path).exists() && !path.exists());
        std::fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn an_unwritable_place_is_a_write_error() {
        let path = Path::new("/nonexistent-kingpin-dir/out.txt");
        let e = atomic_write(path, |w| w.write_all(b"x")).unwrap_err();
        assert!(matches!(e, AtomicError::Write(_)), "{e:?}");
    }
}
