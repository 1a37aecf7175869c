//! `fmuResourceLocation` → a local path: RFC 3986 `file` URIs (RFC 8089).
//!
//! Accepted: `file:///abs/path`, `file://localhost/abs/path`, `file:/abs/path`
//! (scheme and host case-insensitive), with percent-encoding (`%20`); bytes a
//! lenient host left unescaped (a literal space) are taken as they are. A query or fragment (`?…`, `#…`) is not part of the path and is
//! dropped. Refused, with a reason: no scheme, another scheme, another host,
//! a relative path, a broken `%` escape, an encoded NUL.
//!
//! On Windows the same URIs name drives and servers
//! ([`file_uri_to_windows_path`], a pure function tested on every platform):
//! `file:///C:/dir`, `file:/C:/dir`, `file://localhost/C:/dir`, `file:C:/dir`,
//! `file:///C|/dir` → `C:\dir`; `file://server/share/dir` and
//! `file:////server/share/dir` → `\\server\share\dir` (UNC). The decoded
//! bytes must be UTF-8 (`%C3%BC` → `ü`); a path without a drive or a server is
//! refused, as Windows would take it relative to the current drive.
//!
//! ```
//! use railfmu::fmi::uri::file_uri_to_windows_path;
//! let p = file_uri_to_windows_path(b"file:///C:/my%20fmu/resources").unwrap();
//! assert_eq!(p, r"C:\my fmu\resources");
//! # #[cfg(unix)]
//! # {
//! use railfmu::fmi::uri::file_uri_to_path;
//! let p = file_uri_to_path(b"file:///tmp/my%20fmu/resources").unwrap();
//! assert_eq!(p, std::path::PathBuf::from("/tmp/my fmu/resources"));
//! # }
//! ```

use std::path::PathBuf;

/// Why a resource location is not a usable file URI.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum UriError {
    /// No `scheme:` at the start.
    #[error("'{0}' is not a URI (expected file:///absolute/path)")]
    NoScheme(String),
    /// A scheme other than `file`.
    #[error("'{uri}' has the scheme '{scheme}'; only file: URIs can be read")]
    Scheme {
        /// The whole URI.
        uri: String,
        /// Its scheme.
        scheme: String,
    },
    /// `file://host/…` with a host other than empty or `localhost`.
    #[error("'{uri}' names the host '{host}'; only local files (file:///… or file://localhost/…) can be read")]
    Host {
        /// The whole URI.
        uri: String,
        /// Its host.
        host: String,
    },
    /// The path is empty or not absolute.
    #[error("'{0}' has no absolute path (expected file:///absolute/path)")]
    NotAbsolute(String),
    /// `%` not followed by two hexadecimal digits.
    #[error("'{uri}' has a broken percent-escape at byte {at} (expected %XX with hexadecimal digits)")]
    Percent {
        /// The whole URI.
        uri: String,
        /// Byte offset of the `%`.
        at: usize,
    },
    /// `%00`: a path cannot contain NUL.
    #[error("'{0}' encodes a NUL byte (%00), which no path can contain")]
    Nul(String),
    /// Windows: a path that names neither a drive nor a server.
    #[error("'{0}' names no drive or server (expected file:///C:/dir/resources or file://server/share/dir)")]
    NoDrive(String),
    /// Windows: `file://server` without a share.
    #[error("'{uri}' names the server '{host}' but no share (expected file://{host}/share/dir)")]
    NoShare {
        /// The whole URI.
        uri: String,
        /// The server.
        host: String,
    },
    /// Windows: the decoded path is not UTF-8 (Windows paths are Unicode).
    #[error("'{0}' decodes to bytes that are not UTF-8 (percent-encode the path's characters as UTF-8, e.g. ü as %C3%BC)")]
    NotUtf8(String),
}

/// A file URI taken apart: the host of `//host` (None without `//`) and the
/// path after it, still percent-encoded, with its byte offset in the URI.
struct Parts<'a> {
    host: Option<&'a [u8]>,
    path: &'a [u8],
    offset: usize,
}

/// Checks the scheme, drops a query or fragment and splits off the host.
fn split(uri: &[u8]) -> Result<Parts<'_>, UriError> {
    let text = || String::from_utf8_lossy(uri).into_owned();
    let colon = uri.iter().position(|&b| b == b':').ok_or_else(|| UriError::NoScheme(text()))?;
    let scheme = &uri[..colon];
    // A one-letter "scheme" is a bare Windows path (C:\dir), not a URI.
    let scheme_ok = scheme.len() > 1
        && scheme.first().is_some_and(u8::is_ascii_alphabetic)
        && scheme.iter().all(|&b| b.is_ascii_alphanumeric() || matches!(b, b'+' | b'-' | b'.'));
    if !scheme_ok {
        return Err(UriError::NoScheme(text()));
    }
    if !scheme.eq_ignore_ascii_case(b"file") {
        return Err(UriError::Scheme { uri: text(), scheme: String::from_utf8_lossy(scheme).into_owned() });
    }
    let rest = &uri[colon + 1..];
    let end = rest.iter().position(|&b| b == b'?' || b == b'#').unwrap_or(rest.len());
    let rest = &rest[..end];
    let (host, path) = match rest.strip_prefix(b"//") {
        Some(after) => {
            let slash = after.iter().position(|&b| b == b'/').unwrap_or(after.len());
            (Some(&after[..slash]), &after[slash..])
        }
        None => (None, rest),
    };
    // `path` is a sub-slice of `uri`: its offset locates a broken escape.
    let offset = path.as_ptr() as usize - uri.as_ptr() as usize;
    Ok(Parts { host, path, offset })
}

/// Whether `host` is empty or `localhost` (the local machine).
fn is_local(host: &[u8]) -> bool {
    host.is_empty() || host.eq_ignore_ascii_case(b"localhost")
}

/// Percent-decodes the part of `uri` at `offset`, with the errors of the URI.
fn decode(uri: &[u8], part: &[u8], offset: usize) -> Result<Vec<u8>, UriError> {
    let text = || String::from_utf8_lossy(uri).into_owned();
    percent_decode(part).map_err(|i| match i {
        Some(i) => UriError::Percent { uri: text(), at: offset + i },
        None => UriError::Nul(text()),
    })
}

/// Decodes a `file` URI into a local path (POSIX: the decoded bytes as they are).
#[cfg(not(windows))]
pub fn file_uri_to_path(uri: &[u8]) -> Result<PathBuf, UriError> {
    let text = || String::from_utf8_lossy(uri).into_owned();
    let parts = split(uri)?;
    if let Some(host) = parts.host.filter(|h| !is_local(h)) {
        return Err(UriError::Host { uri: text(), host: String::from_utf8_lossy(host).into_owned() });
    }
    if !parts.path.starts_with(b"/") {
        return Err(UriError::NotAbsolute(text()));
    }
    Ok(bytes_to_path(decode(uri, parts.path, parts.offset)?))
}

/// Decodes a `file` URI into a local path (Windows: see
/// [`file_uri_to_windows_path`]; `std::path` takes the UTF-8 text to UTF-16,
/// so non-ASCII names work).
#[cfg(windows)]
pub fn file_uri_to_path(uri: &[u8]) -> Result<PathBuf, UriError> {
    file_uri_to_windows_path(uri).map(PathBuf::from)
}

/// Decodes a `file` URI into a Windows path: a drive path (`C:\dir`) or a UNC
/// path (`\\server\share\dir`), `/` turned into `\`. Pure text work, the same
/// on every platform; [`file_uri_to_path`] uses it on Windows.
pub fn file_uri_to_windows_path(uri: &[u8]) -> Result<String, UriError> {
    let text = || String::from_utf8_lossy(uri).into_owned();
    let parts = split(uri)?;
    let utf8 = |bytes: Vec<u8>| String::from_utf8(bytes).map_err(|_| UriError::NotUtf8(text()));
    let host_offset = parts.offset - parts.host.map_or(0, <[u8]>::len);
    let (server, path) = match parts.host {
        // file://C:/dir, a form some hosts write: the "host" is the drive.
        Some(host) if drive_len(host) == Some(host.len()) => {
            let mut local = host.to_vec();
            local.extend_from_slice(parts.path);
            (None, utf8(decode(uri, &local, host_offset)?)?)
        }
        Some(host) if !is_local(host) => (Some(utf8(decode(uri, host, host_offset)?)?), utf8(decode(uri, parts.path, parts.offset)?)?),
        _ => {
            let path = utf8(decode(uri, parts.path, parts.offset)?)?;
            // file:////server/share/dir: the server in the path.
            match path.strip_prefix("//") {
                Some(unc) => {
                    let slash = unc.find('/').unwrap_or(unc.len());
                    (Some(unc[..slash].to_string()), unc[slash..].to_string())
                }
                None => (None, path),
            }
        }
    };
    match server {
        Some(server) => {
            let share = path.trim_start_matches('/');
            if server.is_empty() || share.split('/').next().is_none_or(str::is_empty) {
                return Err(UriError::NoShare { uri: text(), host: server });
            }
            Ok(format!("\\\\{server}\\{}", share.replace('/', "\\")))
        }
        None => {
            // /C:/dir (or C:/dir after file:) → C:\dir; C| is the old form of C:.
            let local = path.strip_prefix('/').unwrap_or(&path);
            let Some(n) = drive_len(local.as_bytes()) else { return Err(UriError::NoDrive(text())) };
            let after = &local[n..];
            if !(after.is_empty() || after.starts_with('/')) {
                return Err(UriError::NoDrive(text()));
            }
            let after = if after.is_empty() { "/" } else { after };
            Ok(format!("{}:{}", &local[..1], after.replace('/', "\\")))
        }
    }
}

/// 2 when `s` starts with a drive (`C:` or `C|`), else None.
fn drive_len(s: &[u8]) -> Option<usize> {
    (s.len() >= 2 && s[0].is_ascii_alphabetic() && matches!(s[1], b':' | b'|')).then_some(2)
}

/// Decodes `%XX` escapes; Err(Some(i)): broken escape at `i`, Err(None): NUL.
fn percent_decode(s: &[u8]) -> Result<Vec<u8>, Option<usize>> {
    let mut out = Vec::with_capacity(s.len());
    let mut i = 0;
    while i < s.len() {
        if s[i] == b'%' {
            let hex = |b: u8| (b as char).to_digit(16);
            let (Some(hi), Some(lo)) = (s.get(i + 1).and_then(|&b| hex(b)), s.get(i + 2).and_then(|&b| hex(b))) else {
                return Err(Some(i));
            };
            let byte = (hi * 16 + lo) as u8;
            if byte == 0 {
                return Err(None);
            }
            out.push(byte);
            i += 3;
        } else {
            out.push(s[i]);
            i += 1;
        }
    }
    Ok(out)
}

#[cfg(unix)]
fn bytes_to_path(b: Vec<u8>) -> PathBuf {
    use std::os::unix::ffi::OsStringExt;
    PathBuf::from(std::ffi::OsString::from_vec(b))
}

#[cfg(not(any(unix, windows)))]
fn bytes_to_path(b: Vec<u8>) -> PathBuf {
    PathBuf::from(String::from_utf8_lossy(&b).into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    fn ok(uri: &str) -> String {
        file_uri_to_path(uri.as_bytes()).unwrap().to_str().unwrap().to_string()
    }

    #[test]
    #[cfg(unix)]
    fn the_usual_forms() {
        assert_eq!(ok("file:///tmp/fmu/resources"), "/tmp/fmu/resources");
        assert_eq!(ok("file:///tmp/fmu/resources/"), "/tmp/fmu/resources/");
        assert_eq!(ok("file:/tmp/fmu/resources"), "/tmp/fmu/resources");
        assert_eq!(ok("file://localhost/tmp/fmu"), "/tmp/fmu");
        assert_eq!(ok("FILE://LocalHost/tmp/fmu"), "/tmp/fmu");
        assert_eq!(ok("file:///"), "/");
    }

    #[test]
    #[cfg(unix)]
    fn percent_encoding_and_literal_spaces() {
        assert_eq!(ok("file:///tmp/my%20fmu/r%C3%A9sources"), "/tmp/my fmu/résources");
        assert_eq!(ok("file:///tmp/my fmu/resources"), "/tmp/my fmu/resources");
        assert_eq!(ok("file:///tmp/100%25/x"), "/tmp/100%/x");
        assert_eq!(ok("file:///tmp/a%2fb"), "/tmp/a/b");
        assert_eq!(ok("file:///tmp/a%23b?query#frag"), "/tmp/a#b");
    }

    #[test]
    #[cfg(unix)]
    fn refusals_say_why() {
        let err = |u: &str| file_uri_to_path(u.as_bytes()).unwrap_err();
        assert!(matches!(err("/tmp/fmu"), UriError::NoScheme(_)));
        assert!(matches!(err(""), UriError::NoScheme(_)));
        assert!(matches!(err("1x:/tmp"), UriError::NoScheme(_)));
        assert!(matches!(err("http://example.com/fmu"), UriError::Scheme { scheme, .. } if scheme == "http"));
        assert!(matches!(err("file://server/share/fmu"), UriError::Host { host, .. } if host == "server"));
        assert!(matches!(err("file:relative/path"), UriError::NotAbsolute(_)));
        assert!(matches!(err("file://localhost"), UriError::NotAbsolute(_)));
        assert_eq!(err("file:///tmp/a%2"), UriError::Percent { uri: "file:///tmp/a%2".into(), at: 13 });
        assert_eq!(err("file:///tmp/%zz"), UriError::Percent { uri: "file:///tmp/%zz".into(), at: 12 });
        assert_eq!(err("file://localhost/%g0"), UriError::Percent { uri: "file://localhost/%g0".into(), at: 17 });
        assert!(matches!(err("file:///tmp/a%00b"), UriError::Nul(_)));
        let msg = err("http://x/y").to_string();
        assert!(msg.contains("http://x/y") && msg.contains("only file:"), "{msg}");
    }

    // The Windows forms, decoded by the pure function on every platform. The
    // expected paths are written out by hand from RFC 8089 (§2, Appendix E.2
    // for drive letters incl. `C|`, E.3 for UNC) and RFC 3986 §2.1
    // (percent-encoding of UTF-8 octets).
    fn win(uri: &str) -> String {
        file_uri_to_windows_path(uri.as_bytes()).unwrap_or_else(|e| panic!("{uri}: {e}"))
    }

    fn win_err(uri: &str) -> UriError {
        file_uri_to_windows_path(uri.as_bytes()).unwrap_err()
    }

    #[test]
    fn windows_drive_forms() {
        for uri in [
            "file:///C:/dir/resources",
            "file:/C:/dir/resources",
            "file://localhost/C:/dir/resources",
            "FILE://LocalHost/C:/dir/resources",
            "file:C:/dir/resources",
            "file:///C|/dir/resources",
            "file://C:/dir/resources",
            "file:///C:/dir/resources?query#fragment",
        ] {
            assert_eq!(win(uri), r"C:\dir\resources", "{uri}");
        }
        assert_eq!(win("file:///Z:/work/fmu/resources/"), r"Z:\work\fmu\resources\");
        assert_eq!(win("file:///d:/x"), r"d:\x");
        assert_eq!(win("file:///C:/"), r"C:\");
        assert_eq!(win("file:///C:"), r"C:\");
    }

    #[test]
    fn windows_percent_encoding_and_non_ascii() {
        assert_eq!(win("file:///C:/my%20fmu/resources"), r"C:\my fmu\resources");
        assert_eq!(win("file:///C:/my fmu/resources"), r"C:\my fmu\resources");
        // ü is U+00FC, UTF-8 C3 BC; 日 is U+65E5, UTF-8 E6 97 A5.
        assert_eq!(win("file:///C:/Users/J%C3%BCrgen/fmu"), r"C:\Users\Jürgen\fmu");
        assert_eq!(win("file:///C:/Users/J%c3%bcrgen/fmu"), r"C:\Users\Jürgen\fmu");
        assert_eq!(win("file:///C:/Users/Jürgen/%E6%97%A5"), r"C:\Users\Jürgen\日");
        assert_eq!(win("file:///C%3A/dir"), r"C:\dir");
        assert_eq!(win("file:///C:/100%25/a%2Fb%5Cc"), r"C:\100%\a\b\c");
        assert_eq!(win("file://server/sh%20are/d%C3%BCr"), r"\\server\sh are\dür");
    }

    #[test]
    fn windows_unc_forms() {
        assert_eq!(win("file://server/share/dir"), r"\\server\share\dir");
        assert_eq!(win("file://server/share/dir/"), r"\\server\share\dir\");
        assert_eq!(win("file://server/share"), r"\\server\share");
        assert_eq!(win("file:////server/share/dir"), r"\\server\share\dir");
        assert_eq!(win("file://fs.example.org/fmus/coach/resources"), r"\\fs.example.org\fmus\coach\resources");
    }

    #[test]
    fn windows_refusals_say_why() {
        assert!(matches!(win_err("file:///dir/resources"), UriError::NoDrive(_)));
        assert!(matches!(win_err("file://localhost/dir"), UriError::NoDrive(_)));
        assert!(matches!(win_err("file:dir/resources"), UriError::NoDrive(_)));
        assert!(matches!(win_err("file:///C:dir"), UriError::NoDrive(_)));
        assert!(matches!(win_err("file:///"), UriError::NoDrive(_)));
        assert!(matches!(win_err("file:///1:/dir"), UriError::NoDrive(_)));
        assert!(matches!(win_err("file://server"), UriError::NoShare { host, .. } if host == "server"));
        assert!(matches!(win_err("file://server/"), UriError::NoShare { host, .. } if host == "server"));
        assert!(matches!(win_err("file:////server"), UriError::NoShare { host, .. } if host == "server"));
        // A bare Windows path is not a URI (one-letter "scheme").
        assert!(matches!(win_err(r"C:\dir\resources"), UriError::NoScheme(_)));
        assert!(matches!(win_err("C:/dir"), UriError::NoScheme(_)));
        assert!(matches!(win_err("http://server/share"), UriError::Scheme { scheme, .. } if scheme == "http"));
        // %FF is no UTF-8 sequence; %C3 alone is a truncated one.
        assert!(matches!(win_err("file:///C:/a%FFb"), UriError::NotUtf8(_)));
        assert!(matches!(win_err("file:///C:/a%C3"), UriError::NotUtf8(_)));
        assert!(matches!(win_err("file:///C:/a%00b"), UriError::Nul(_)));
        // Byte offsets of the broken escape in the whole URI.
        assert_eq!(win_err("file:///C:/a%2"), UriError::Percent { uri: "file:///C:/a%2".into(), at: 12 });
        assert_eq!(win_err("file://ser%zver/share"), UriError::Percent { uri: "file://ser%zver/share".into(), at: 10 });
        assert_eq!(win_err("file://C:/a%g"), UriError::Percent { uri: "file://C:/a%g".into(), at: 11 });
        let msg = win_err("file:///dir").to_string();
        assert!(msg.contains("file:///dir") && msg.contains("file:///C:/"), "{msg}");
        let msg = win_err("file:///C:/%FF").to_string();
        assert!(msg.contains("UTF-8") && msg.contains("%C3%BC"), "{msg}");
    }

    #[test]
    #[cfg(unix)]
    fn posix_refuses_what_windows_reads_as_a_server() {
        // The same URI: a UNC path on Windows, another host on POSIX.
        assert!(matches!(file_uri_to_path(b"file://server/share/dir"), Err(UriError::Host { .. })));
        assert!(matches!(file_uri_to_path(b"C:/dir"), Err(UriError::NoScheme(_))));
    }
}
