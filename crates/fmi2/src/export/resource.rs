//! `fmuResourceLocation` (FMI 2.0 §2.1.5): a URI, in practice a `file:` URI, of the FMU's extracted
//! `resources/` folder.

use std::path::PathBuf;

/// Decodes `%XX` escapes. Invalid escapes are an error rather than passed through, so a mangled URI is
/// reported instead of pointing somewhere unexpected.
fn percent_decode(s: &str) -> Result<String, String> {
    let bytes = s.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = bytes.get(i + 1..i + 3).and_then(|h| std::str::from_utf8(h).ok());
            let byte = hex.and_then(|h| u8::from_str_radix(h, 16).ok());
            match byte {
                Some(b) => out.push(b),
                None => return Err(format!("invalid percent escape at byte {i} of `{s}`")),
            }
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).map_err(|_| format!("`{s}` does not decode to UTF-8"))
}

/// Parses a resource location into a local directory path. Accepted: `file:///abs/path`,
/// `file://localhost/abs/path`, `file:/abs/path`, each percent-decoded, and (leniently, since some hosts
/// pass one) a plain absolute path. Other schemes and remote hosts are refused.
pub fn parse_file_uri(uri: &str) -> Result<PathBuf, String> {
    let path = if let Some(rest) = uri.strip_prefix("file://") {
        if rest.starts_with('/') {
            rest.to_owned()
        } else if let Some(p) = rest.strip_prefix("localhost/") {
            format!("/{p}")
        } else {
            return Err(format!("fmuResourceLocation `{uri}` names a remote host; only local file URIs are supported"));
        }
    } else if let Some(rest) = uri.strip_prefix("file:") {
        if !rest.starts_with('/') {
            return Err(format!("fmuResourceLocation `{uri}` is not an absolute file URI"));
        }
        rest.to_owned()
    } else if uri.starts_with('/') {
        uri.to_owned()
    } else {
        return Err(format!("fmuResourceLocation `{uri}` is not a file URI"));
    };
    Ok(PathBuf::from(percent_decode(&path)?))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_three_file_uri_forms_give_the_same_path() {
        for uri in ["file:///tmp/a%20b/resources", "file:/tmp/a%20b/resources", "file://localhost/tmp/a%20b/resources"]
        {
            assert_eq!(parse_file_uri(uri).unwrap(), PathBuf::from("/tmp/a b/resources"), "{uri}");
        }
    }

    #[test]
    fn utf8_percent_escapes_decode() {
        assert_eq!(parse_file_uri("file:///tmp/b%C5%93uf").unwrap(), PathBuf::from("/tmp/bœuf"));
    }

    #[test]
    fn bad_locations_are_refused_with_a_reason() {
        assert!(parse_file_uri("http://example.com/r").unwrap_err().contains("not a file URI"));
        assert!(parse_file_uri("file://server/share").unwrap_err().contains("remote host"));
        assert!(parse_file_uri("file:relative/dir").unwrap_err().contains("absolute"));
        assert!(parse_file_uri("file:///tmp/%zz").unwrap_err().contains("percent"));
        assert!(parse_file_uri("file:///tmp/%4").unwrap_err().contains("percent"));
    }
}
