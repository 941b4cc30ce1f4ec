//! Step 1: the header lines of a `.crg` file, and of the file it references.
//!
//! Lines end at LF, CR LF or CR and are ISO-8859-1 (the specification's coding). A block opens
//! at its `$` keyword (matched as the C library matches: case-insensitively, by prefix) and ends
//! at a line that starts with `$`; `*` in the first column (after blanks) makes a comment line,
//! `!` an inline comment. Where the C library would silently skip a block (a keyword that opens
//! while another block is open: the C library takes that line as the end of the open block) or
//! a line (text outside any block), the reader refuses with the file:line.
//!
//! `$ROAD_CRG_FILE` names a file (relative to the referencing file's directory; `$VAR` is an
//! environment variable) that is read in place, one level deeper. As in the C library, a
//! `$ROAD_CRG_MODS` block of the top file always replaces the modifiers in force, and one of a
//! referenced file only counts if no block was read before; a file without one keeps OpenCRG's
//! default modifiers. The same holds for `$ROAD_CRG_OPTS`.

use super::{trunc, At};
use crate::io::ProfileError;
use std::borrow::Cow;
use std::path::{Path, PathBuf};

/// `keyword = value` as written in a block (keyword in lower case), and where.
#[derive(Debug, Clone)]
pub(super) struct Setting {
    pub key: String,
    pub value: String,
    pub at: At,
}

/// The modifiers in force: OpenCRG's defaults, or the `$ROAD_CRG_MODS` block that replaced them.
pub(super) enum Mods {
    Default,
    Block(Vec<Setting>),
}

/// The bytes after the `$$$$` line of the file that holds the data; `at` is that line.
pub(super) struct Data<'a> {
    pub bytes: Cow<'a, [u8]>,
    pub offset: usize,
    pub at: At,
}

/// What the header lines hold.
pub(super) struct Loaded<'a> {
    pub road: Vec<Setting>,
    /// The lines of `$KD_DEFINITION`, inline comments removed.
    pub definition: Vec<(String, At)>,
    pub data: Data<'a>,
    pub mods: Mods,
    pub opts: Vec<Setting>,
}

/// How deep file references may nest.
const MAX_LEVELS: usize = 8;

pub(super) fn from_path(path: &Path) -> Result<Loaded<'static>, ProfileError> {
    let file = path.display().to_string();
    let bytes = std::fs::read(path).map_err(|e| At::new(&file, None).err(format!("cannot read: {e}")))?;
    let mut reader = Reader::new(path.canonicalize().ok());
    reader.read_file(
        Cow::Owned(bytes),
        &file,
        Some(path.parent().unwrap_or(Path::new(""))),
    )?;
    reader.finish(&file)
}

pub(super) fn from_bytes<'a>(bytes: &'a [u8], file: &str) -> Result<Loaded<'a>, ProfileError> {
    let mut reader = Reader::new(None);
    reader.read_file(Cow::Borrowed(bytes), file, None)?;
    reader.finish(file)
}

/// The `$ROAD_CRG` keywords; the last assignment of a keyword counts (as in the C library).
pub(super) struct Keywords<'s> {
    settings: &'s [Setting],
}

impl<'s> Keywords<'s> {
    pub fn new(settings: &'s [Setting]) -> Keywords<'s> {
        Keywords { settings }
    }

    /// The value of `key` (lower case) and its line, if the file sets it.
    pub fn get(&self, key: &str) -> Result<Option<(f64, At)>, ProfileError> {
        match self.settings.iter().rev().find(|s| s.key == key) {
            None => Ok(None),
            Some(s) => Ok(Some((real(s)?, s.at.clone()))),
        }
    }
}

/// The value of a setting as a finite number (strict: `1,5` or `0.0 m` are refused, where the
/// C library's `atof` would read 1 and 0).
pub(super) fn real(s: &Setting) -> Result<f64, ProfileError> {
    s.value
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| {
            s.at.err(format!(
                "{} = {:?} is not a finite number",
                s.key,
                trunc(&s.value)
            ))
        })
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Block {
    Comment,
    Road,
    Mods,
    Opts,
    File,
    Definition,
    /// `$ROAD_CRG_MPRO` (map projection): x, y only.
    Ignored,
}

impl Block {
    fn name(self) -> &'static str {
        match self {
            Block::Comment => "$CT",
            Block::Road => "$ROAD_CRG",
            Block::Mods => "$ROAD_CRG_MODS",
            Block::Opts => "$ROAD_CRG_OPTS",
            Block::File => "$ROAD_CRG_FILE",
            Block::Definition => "$KD_DEFINITION",
            Block::Ignored => "$ROAD_CRG_MPRO",
        }
    }
}

/// What a line that starts with `$` is.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Tag {
    Open(Block),
    Data,
    End,
}

fn tag(line: &str) -> Tag {
    let up = line.to_ascii_uppercase();
    const BLOCKS: [(&str, Block); 7] = [
        ("$ROAD_CRG_MODS", Block::Mods),
        ("$ROAD_CRG_OPTS", Block::Opts),
        ("$ROAD_CRG_FILE", Block::File),
        ("$ROAD_CRG_MPRO", Block::Ignored),
        ("$ROAD_CRG", Block::Road),
        ("$CT", Block::Comment),
        ("$KD_DEFINITION", Block::Definition),
    ];
    if let Some(&(_, b)) = BLOCKS.iter().find(|(name, _)| up.starts_with(name)) {
        Tag::Open(b)
    } else if up.starts_with("$$$$") {
        Tag::Data
    } else {
        Tag::End
    }
}

/// The reading state across the file and the files it references (the C library's levels).
struct Reader<'a> {
    level: usize,
    /// The level whose `$ROAD_CRG_MODS` / `$ROAD_CRG_OPTS` block is in force.
    mod_level: Option<usize>,
    opt_level: Option<usize>,
    road: Vec<Setting>,
    definition: Option<Vec<(String, At)>>,
    data: Option<Data<'a>>,
    mods: Mods,
    opts: Vec<Setting>,
    /// The files being read, outermost first (to refuse a reference back to one of them).
    chain: Vec<PathBuf>,
}

/// One file's state: its open block, its file reference, its first own data block.
#[derive(Default)]
struct FileState {
    block: Option<Block>,
    reference: Option<(String, At)>,
    own: Option<(Block, At)>,
}

impl<'a> Reader<'a> {
    fn new(top: Option<PathBuf>) -> Reader<'a> {
        Reader {
            level: 0,
            mod_level: None,
            opt_level: None,
            road: Vec::new(),
            definition: None,
            data: None,
            mods: Mods::Default,
            opts: Vec::new(),
            chain: top.into_iter().collect(),
        }
    }

    fn finish(self, file: &str) -> Result<Loaded<'a>, ProfileError> {
        let Some(data) = self.data else {
            return Err(At::new(file, None).err("no data: no file holds a `$$$$` line"));
        };
        Ok(Loaded {
            road: self.road,
            definition: self.definition.unwrap_or_default(),
            data,
            mods: self.mods,
            opts: self.opts,
        })
    }

    fn read_file(
        &mut self,
        bytes: Cow<'a, [u8]>,
        file: &str,
        dir: Option<&Path>,
    ) -> Result<(), ProfileError> {
        let whole = At::new(file, None);
        if bytes.is_empty() {
            return Err(whole.err("empty file: not an OpenCRG file"));
        }
        let start = if bytes.starts_with(b"\xEF\xBB\xBF") { 3 } else { 0 };
        let mut lines = Lines::new(&bytes, start, 0);
        let mut state = FileState::default();
        let mut data_at = None;
        while let Some((no, raw)) = lines.next() {
            let at = whole.line(no);
            let line = header_text(raw).map_err(|m| at.err(m))?;
            if no == 1 && !line.starts_with('$') && !line.starts_with('*') {
                return Err(at.err(format!(
                    "{:?} does not start an OpenCRG header (`$CT`, `$ROAD_CRG`, ...)",
                    trunc(&line)
                )));
            }
            if self.header_line(&mut state, &line, &at, dir)? {
                data_at = Some((at, lines.pos));
                break;
            }
        }
        let lines_read = lines.no;
        match data_at {
            Some((at, offset)) => {
                self.data = Some(Data { bytes, offset, at });
                Ok(())
            }
            None if state.block == Some(Block::File) => Err(whole
                .err("truncated: the `$ROAD_CRG_FILE` block is not ended by a `$` line, so no file is read")),
            None if state.reference.is_some() => Ok(()),
            None => Err(whole.err(format!(
                "truncated: no `$$$$` line ends the header after {lines_read} lines"
            ))),
        }
    }

    /// One header line; true at the `$$$$` line that starts the data.
    fn header_line(
        &mut self,
        f: &mut FileState,
        line: &str,
        at: &At,
        dir: Option<&Path>,
    ) -> Result<bool, ProfileError> {
        let t = line.trim_start();
        match f.block {
            // The comment block and the file names end at a `$` in the first column.
            Some(Block::Comment) if !line.starts_with('$') => return Ok(false),
            Some(Block::File) if !line.starts_with('$') => {
                if !(t.is_empty() || t.starts_with('*')) {
                    file_name_item(f, t, at);
                }
                return Ok(false);
            }
            _ => {}
        }
        if t.is_empty() || t.starts_with('*') {
            return Ok(false);
        }
        if t.starts_with('$') {
            if let Some(open) = f.block {
                return self.end_block(f, open, t, at, dir).map(|_| false);
            }
            return match tag(t) {
                Tag::End => Ok(false),
                Tag::Data => self.data_line(f, at).map(|_| true),
                Tag::Open(b) => self.open_block(f, b, at).map(|_| false),
            };
        }
        let body = t.split('!').next().unwrap_or("").trim();
        match f.block {
            None => Err(at.err(format!(
                "{:?} lies outside any block (`$ROAD_CRG`, `$KD_DEFINITION`, ...)",
                trunc(t)
            ))),
            _ if body.is_empty() => Ok(false),
            Some(Block::Road) => {
                self.road.push(setting(body, at)?);
                Ok(false)
            }
            Some(Block::Mods) => {
                let s = setting(body, at)?;
                if let (true, Mods::Block(list)) = (self.enabled(self.mod_level), &mut self.mods) {
                    list.push(s);
                }
                Ok(false)
            }
            Some(Block::Opts) => {
                let s = setting(body, at)?;
                if self.enabled(self.opt_level) {
                    self.opts.push(s);
                }
                Ok(false)
            }
            Some(Block::Definition) => {
                if let Some(d) = self.definition.as_mut() {
                    d.push((body.to_string(), at.clone()));
                }
                Ok(false)
            }
            Some(Block::Ignored | Block::Comment | Block::File) => Ok(false),
        }
    }

    /// Whether a modifier or option line at this level counts (the C library's rule).
    fn enabled(&self, level_in_force: Option<usize>) -> bool {
        self.level == 0 || level_in_force == Some(self.level)
    }

    fn open_block(&mut self, f: &mut FileState, b: Block, at: &At) -> Result<(), ProfileError> {
        match b {
            Block::Road | Block::Definition => {
                if let Some((_, r)) = &f.reference {
                    return Err(at.err(format!(
                        "{}: this file references another (`$ROAD_CRG_FILE` at line {}), so it may hold only $CT, $ROAD_CRG_MODS and $ROAD_CRG_OPTS",
                        b.name(),
                        r.line.unwrap_or(0)
                    )));
                }
                if b == Block::Definition {
                    if self.definition.is_some() {
                        return Err(at.err("a second $KD_DEFINITION block"));
                    }
                    self.definition = Some(Vec::new());
                }
                f.own.get_or_insert((b, at.clone()));
            }
            Block::File => {
                if let Some((own, o)) = &f.own {
                    return Err(at.err(format!(
                        "$ROAD_CRG_FILE: this file holds its own data ({} at line {}), so it cannot reference another",
                        own.name(),
                        o.line.unwrap_or(0)
                    )));
                }
                if f.reference.is_some() {
                    return Err(at.err("a second $ROAD_CRG_FILE block"));
                }
                f.reference = Some((String::new(), at.clone()));
            }
            Block::Mods => {
                if self.level == 0 || self.mod_level.is_none() {
                    self.mods = Mods::Block(Vec::new());
                    self.mod_level = Some(self.level);
                }
            }
            Block::Opts => {
                if self.level == 0 || self.opt_level.is_none() {
                    self.opts.clear();
                    self.opt_level = Some(self.level);
                }
            }
            Block::Comment | Block::Ignored => {}
        }
        f.block = Some(b);
        Ok(())
    }

    fn end_block(
        &mut self,
        f: &mut FileState,
        open: Block,
        t: &str,
        at: &At,
        dir: Option<&Path>,
    ) -> Result<(), ProfileError> {
        let next = match tag(t) {
            Tag::End => None,
            Tag::Data => Some("`$$$$`"),
            Tag::Open(b) => Some(b.name()),
        };
        if let Some(next) = next {
            return Err(at.err(format!(
                "{next} begins while {} is open: end each block with a `$` line (the OpenCRG C library takes this line as the end of {} and skips what follows)",
                open.name(),
                open.name()
            )));
        }
        f.block = None;
        if open == Block::File {
            self.include(f, dir)?;
        }
        Ok(())
    }

    fn data_line(&mut self, f: &FileState, at: &At) -> Result<(), ProfileError> {
        if let Some((_, r)) = &f.reference {
            return Err(at.err(format!(
                "`$$$$`: this file references another (`$ROAD_CRG_FILE` at line {}), so it cannot hold data",
                r.line.unwrap_or(0)
            )));
        }
        if self.definition.is_none() {
            return Err(at.err("`$$$$` before any $KD_DEFINITION block: the data's channels are not defined"));
        }
        Ok(())
    }

    /// Reads the file that the ended `$ROAD_CRG_FILE` block names, one level deeper.
    fn include(&mut self, f: &FileState, dir: Option<&Path>) -> Result<(), ProfileError> {
        let Some((name, at)) = &f.reference else {
            return Ok(());
        };
        if name.is_empty() {
            return Err(at.err("$ROAD_CRG_FILE names no file"));
        }
        let Some(dir) = dir else {
            return Err(at.err(format!(
                "$ROAD_CRG_FILE {name}: a file reference is read relative to the referencing file: read it from its path"
            )));
        };
        let name = expand_env(name).map_err(|var| {
            at.err(format!(
                "$ROAD_CRG_FILE {name}: the environment variable {var} is not set"
            ))
        })?;
        let path = if Path::new(&name).is_absolute() {
            PathBuf::from(&name)
        } else {
            dir.join(&name)
        };
        if self.level + 1 >= MAX_LEVELS {
            return Err(at.err(format!(
                "$ROAD_CRG_FILE {name}: file references nest deeper than {MAX_LEVELS} files"
            )));
        }
        let bytes = std::fs::read(&path).map_err(|e| {
            at.err(format!(
                "$ROAD_CRG_FILE {name}: cannot read {}: {e}",
                path.display()
            ))
        })?;
        let canonical = path.canonicalize().unwrap_or_else(|_| path.clone());
        if self.chain.contains(&canonical) {
            return Err(at.err(format!(
                "$ROAD_CRG_FILE {name}: refers back to a file that references it"
            )));
        }
        self.chain.push(canonical);
        self.level += 1;
        let file = path.display().to_string();
        let result = self.read_file(Cow::Owned(bytes), &file, path.parent());
        self.level -= 1;
        self.chain.pop();
        result
    }
}

/// A line of file names adds its first word (up to a blank or `!`), as in the C library: a long
/// name may be split over lines.
fn file_name_item(f: &mut FileState, t: &str, at: &At) {
    if let Some((name, first)) = f.reference.as_mut() {
        if name.is_empty() {
            *first = at.clone();
        }
        name.extend(t.chars().take_while(|&c| c != ' ' && c != '\t' && c != '!'));
    }
}

/// Replaces `$NAME` (up to the next `/`) by the environment variable; Err(NAME) if it is unset.
fn expand_env(name: &str) -> Result<String, String> {
    let mut out = String::new();
    let mut rest = name;
    while let Some(i) = rest.find('$') {
        out.push_str(&rest[..i]);
        let after = &rest[i + 1..];
        let end = after.find('/').unwrap_or(after.len());
        let var = &after[..end];
        out.push_str(&std::env::var(var).map_err(|_| var.to_string())?);
        rest = &after[end..];
    }
    out.push_str(rest);
    Ok(out)
}

fn setting(body: &str, at: &At) -> Result<Setting, ProfileError> {
    let Some((key, value)) = body.split_once('=') else {
        return Err(at.err(format!("expected `keyword = value`, found {:?}", trunc(body))));
    };
    Ok(Setting {
        key: key.trim().to_ascii_lowercase(),
        value: value.trim().to_string(),
        at: at.clone(),
    })
}

/// A header line as text (ISO-8859-1), trailing blanks removed; control characters mean that
/// binary data was met before the `$$$$` line.
fn header_text(raw: &[u8]) -> Result<String, String> {
    if raw.iter().any(|&b| (b < 0x20 && b != b'\t') || b == 0x7f) {
        return Err(
            "not a text line: binary data before the `$$$$` line (not an OpenCRG file, or its header is cut)"
                .into(),
        );
    }
    Ok(raw
        .iter()
        .map(|&b| b as char)
        .collect::<String>()
        .trim_end()
        .to_string())
}

/// Lines of bytes: each ends at LF, CR LF or CR; `no` counts them from `first_no + 1`.
pub(super) struct Lines<'b> {
    bytes: &'b [u8],
    /// The byte after the last line returned.
    pub pos: usize,
    pub no: usize,
}

impl<'b> Lines<'b> {
    pub fn new(bytes: &'b [u8], pos: usize, first_no: usize) -> Lines<'b> {
        Lines {
            bytes,
            pos,
            no: first_no,
        }
    }
}

impl<'b> Iterator for Lines<'b> {
    type Item = (usize, &'b [u8]);

    fn next(&mut self) -> Option<(usize, &'b [u8])> {
        let rest = self.bytes.get(self.pos..).filter(|r| !r.is_empty())?;
        let end = rest
            .iter()
            .position(|&b| b == b'\n' || b == b'\r')
            .unwrap_or(rest.len());
        let crlf = rest.get(end) == Some(&b'\r') && rest.get(end + 1) == Some(&b'\n');
        self.pos += (end + 1 + crlf as usize).min(rest.len());
        self.no += 1;
        Some((self.no, &rest[..end]))
    }
}
