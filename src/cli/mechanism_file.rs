//! The edge of `tetrapair components --mechanism FILE`: the file read as
//! JSON or TOML into the format-free [`Datum`] tree, which
//! [`crate::mechanism::file::validate`] checks. The format is the
//! extension's (`.json`, `.toml`, in any case); for any other name it is
//! sniffed from the content (a first character `{` is JSON, else TOML),
//! and a syntax error says which format was assumed and why. At most
//! [`MAX_FILE_BYTES`] are read. JSON and TOML stay here, at the front end;
//! the mechanism layer sees plain data.

use crate::mechanism::file::{validate, Datum, MechanismFile, MechanismFileError};
use std::io::Read;

/// The largest mechanism file read (1 MiB; the cube's file has under 1 KB):
/// a larger file, or an endless one such as `/dev/zero`, is refused after
/// reading this much.
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// The format a mechanism file is read in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileFormat {
    /// JSON.
    Json,
    /// TOML.
    Toml,
}

/// The format of the file at `path` with contents `text`, and why: its
/// extension in any case, else the content (see the module docs).
pub fn format_of(path: &str, text: &str) -> (FileFormat, &'static str) {
    let ext = std::path::Path::new(path).extension().map(|e| e.to_string_lossy().to_ascii_lowercase());
    match ext.as_deref() {
        Some("toml") => (FileFormat::Toml, "by its extension"),
        Some("json") => (FileFormat::Json, "by its extension"),
        _ if text.trim_start().starts_with('{') => {
            (FileFormat::Json, "the name has no .json or .toml extension and the text starts with `{`")
        }
        _ => (FileFormat::Toml, "the name has no .json or .toml extension and the text does not start with `{`"),
    }
}

/// Read and validate the file at `path` (at most [`MAX_FILE_BYTES`]).
pub fn load(path: &str) -> Result<MechanismFile, MechanismFileError> {
    validate(&read_datum(path)?)
}

/// Read the file at `path` (at most [`MAX_FILE_BYTES`]) into its plain
/// data, JSON or TOML by [`format_of`], without validating it.
pub fn read_datum(path: &str) -> Result<Datum, MechanismFileError> {
    let io = |e: std::io::Error| MechanismFileError::Io { path: path.into(), error: e.to_string() };
    let mut bytes = Vec::new();
    std::fs::File::open(path).and_then(|f| f.take(MAX_FILE_BYTES + 1).read_to_end(&mut bytes)).map_err(io)?;
    if bytes.len() as u64 > MAX_FILE_BYTES {
        return Err(MechanismFileError::Io {
            path: path.into(),
            error: format!(
                "budget exceeded: the file is larger than {MAX_FILE_BYTES} bytes (1 MiB), the most a mechanism file may have"
            ),
        });
    }
    let text = String::from_utf8(bytes)
        .map_err(|e| MechanismFileError::Io { path: path.into(), error: format!("not UTF-8 text ({e})") })?;
    let (format, why) = format_of(path, &text);
    let hint = |e: MechanismFileError| match e {
        MechanismFileError::Syntax { format, error } if why != "by its extension" => {
            MechanismFileError::Syntax { format, error: format!("{error} (read as {format}: {why})") }
        }
        e => e,
    };
    match format {
        FileFormat::Toml => toml_text_datum(&text).map_err(hint),
        FileFormat::Json => json_text_datum(&text).map_err(hint),
    }
}

/// Parse and validate a JSON mechanism.
pub fn parse_json(text: &str) -> Result<MechanismFile, MechanismFileError> {
    validate(&json_text_datum(text)?)
}

/// Parse and validate a TOML mechanism (read with `toml_edit`).
pub fn parse_toml(text: &str) -> Result<MechanismFile, MechanismFileError> {
    validate(&toml_text_datum(text)?)
}

/// JSON text as plain data.
fn json_text_datum(text: &str) -> Result<Datum, MechanismFileError> {
    let v: serde_json::Value =
        serde_json::from_str(text).map_err(|e| MechanismFileError::Syntax { format: "JSON", error: e.to_string() })?;
    Ok(json_datum(&v))
}

/// TOML text as plain data.
fn toml_text_datum(text: &str) -> Result<Datum, MechanismFileError> {
    let doc: toml_edit::DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| MechanismFileError::Syntax { format: "TOML", error: e.to_string() })?;
    Ok(table_datum(doc.as_table()))
}

fn json_datum(v: &serde_json::Value) -> Datum {
    use serde_json::Value as V;
    match v {
        V::String(s) => Datum::Str(s.clone()),
        V::Number(n) => n.as_i64().map_or_else(|| Datum::Float(n.to_string()), Datum::Int),
        V::Array(a) => Datum::List(a.iter().map(json_datum).collect()),
        V::Object(o) => Datum::Table(o.iter().map(|(k, v)| (k.clone(), json_datum(v))).collect()),
        other => Datum::Other(other.to_string()),
    }
}

fn table_datum(t: &toml_edit::Table) -> Datum {
    Datum::Table(t.iter().filter_map(|(k, item)| item_datum(item).map(|v| (k.to_string(), v))).collect())
}

fn item_datum(item: &toml_edit::Item) -> Option<Datum> {
    match item {
        toml_edit::Item::Value(v) => Some(value_datum(v)),
        toml_edit::Item::Table(t) => Some(table_datum(t)),
        toml_edit::Item::ArrayOfTables(a) => Some(Datum::List(a.iter().map(table_datum).collect())),
        toml_edit::Item::None => None,
    }
}

fn value_datum(v: &toml_edit::Value) -> Datum {
    use toml_edit::Value as V;
    match v {
        V::String(s) => Datum::Str(s.value().clone()),
        V::Integer(i) => Datum::Int(*i.value()),
        V::Float(f) => Datum::Float(f.value().to_string()),
        V::Boolean(b) => Datum::Other(b.value().to_string()),
        V::Datetime(d) => Datum::Other(d.value().to_string()),
        V::Array(a) => Datum::List(a.iter().map(value_datum).collect()),
        V::InlineTable(t) => Datum::Table(t.iter().map(|(k, v)| (k.to_string(), value_datum(v))).collect()),
    }
}

/// The mechanism over Q(√d) of `--mechanism FILE` when the file's
/// coordinates call `sqrt` ([`crate::mechanism::file::validate_over_field`]):
/// `Ok(None)` when no path is given or the file is rational (then
/// [`mechanism_arg`] reads it over Q). The error is the message of exit
/// status 2 (a file that cannot be read, or any defect of a file over K).
pub fn field_mechanism_arg(
    mechanism: Option<&str>,
) -> Result<Option<(String, crate::mechanism::field_mechanism::FieldMechanism)>, String> {
    let Some(path) = mechanism else { return Ok(None) };
    let over = read_datum(path)
        .and_then(|d| crate::mechanism::file::validate_over_field(&d))
        .map_err(|e| format!("--mechanism {path}: {e}"))?;
    Ok(over.map(|f| (f.name.clone().unwrap_or_else(|| path.to_string()), f.mechanism)))
}

/// The mechanism over Q of `--mechanism FILE` or `--parallelepiped "u; v;
/// t"` (at most one is given; clap enforces it): `Ok(None)` when neither
/// is, else the mechanism with a label for the output (the file's `name`,
/// else its path; the flag's text). The error is the message of exit
/// status 2; a valid file over Q(√d) ([`field_mechanism_arg`]) gets one
/// message naming its field and the commands that take it.
pub fn mechanism_arg(
    mechanism: Option<&str>,
    parallelepiped: Option<&str>,
) -> Result<Option<(String, crate::mechanism::Mechanism)>, String> {
    if let Some(path) = mechanism {
        let msg = |e: MechanismFileError| format!("--mechanism {path}: {e}");
        // One read: the file over Q(√d) is refused with one message, else
        // the same data is validated over Q.
        let datum = read_datum(path).map_err(msg)?;
        if let Some(f) = crate::mechanism::file::validate_over_field(&datum).map_err(msg)? {
            return Err(format!(
                "--mechanism {path}: its coordinates lie in Q(sqrt({})); this command takes a mechanism over Q (`tetrapair components --mechanism` and `tetrapair check --mechanism` take one over Q(sqrt(d)))",
                f.mechanism.field().d()
            ));
        }
        let f = validate(&datum).map_err(msg)?;
        return Ok(Some((f.name.clone().unwrap_or_else(|| path.to_string()), f.mechanism)));
    }
    if let Some(text) = parallelepiped {
        let m = crate::mechanism::file::parallelepiped_from_text(text).map_err(|e| format!("--parallelepiped: {e}"))?;
        return Ok(Some((format!("the parallelepiped u, v, t = {text}"), m)));
    }
    Ok(None)
}

/// The sizes "A, B, C" of a mechanism that is the box of Makai and
/// Tarnai (twice its half-sizes), for a command's `--box` path; `None` for
/// any other mechanism.
pub fn box_text(m: &crate::mechanism::Mechanism) -> Option<String> {
    let two = malachite_q::Rational::from(2);
    m.box_half_sizes().map(|h| h.iter().map(|x| (x * &two).to_string()).collect::<Vec<_>>().join(", "))
}
