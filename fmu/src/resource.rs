//! The FMU's `resources/` folder from the `fmuResourceLocation` URI of `fmi2Instantiate`.

use std::path::PathBuf;

/// The local path of a `file:` URI (`file:///tmp/x/resources`, `file:/tmp/x/resources`,
/// `file://localhost/tmp/x/resources`), percent-escapes decoded; none for another scheme
/// or a bad escape.
pub fn local_path(uri: &str) -> Option<PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let path = match rest.strip_prefix("//") {
        Some(authority) => {
            let slash = authority.find('/')?;
            let host = &authority[..slash];
            if !(host.is_empty() || host == "localhost") {
                return None;
            }
            &authority[slash..]
        }
        None => rest,
    };
    let bytes = path.as_bytes();
    let mut decoded = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = std::str::from_utf8(bytes.get(i + 1..i + 3)?).ok()?;
            decoded.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            decoded.push(bytes[i]);
            i += 1;
        }
    }
    Some(PathBuf::from(String::from_utf8(decoded).ok()?))
}

#[cfg(test)]
mod tests {
    use super::local_path;
    use std::path::PathBuf;

    #[test]
    fn file_uris() {
        let p = |s: &str| Some(PathBuf::from(s));
        assert_eq!(
            local_path("file:///tmp/a%20b/resources"),
            p("/tmp/a b/resources")
        );
        assert_eq!(local_path("file:/tmp/x/resources/"), p("/tmp/x/resources/"));
        assert_eq!(local_path("file://localhost/tmp/x"), p("/tmp/x"));
        assert_eq!(local_path("http://host/x"), None);
        assert_eq!(local_path("file://other/x"), None);
        assert_eq!(local_path("file:///x%2"), None);
    }
}
