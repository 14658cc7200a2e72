//! A small lexer of Rust source for the workspace's source rules (`xtask/tests/source_rules.rs`): it
//! splits a file into code and string literals, dropping comments, so a rule can look for a word in code
//! (`unsafe`) or a name in string literals without being fooled by comments and documentation.

/// A piece of a source file, with the line it starts on (1-based).
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Piece {
    /// Code between literals and comments.
    Code(usize, String),
    /// The contents of a string literal (plain, with escapes as written, or raw).
    Str(usize, String),
}

/// The pieces of `src`: code and string literals in order; comments and character literals dropped.
pub fn pieces(src: &str) -> Vec<Piece> {
    let c: Vec<char> = src.chars().collect();
    let at = |i: usize| c.get(i).copied().unwrap_or('\0');
    let (mut i, mut line, mut out) = (0, 1, Vec::new());
    let mut code = (1, String::new());
    let flush = |code: &mut (usize, String), out: &mut Vec<Piece>, line: usize| {
        if !code.1.trim().is_empty() {
            out.push(Piece::Code(code.0, std::mem::take(&mut code.1)));
        }
        *code = (line, String::new());
    };
    while i < c.len() {
        match (at(i), at(i + 1)) {
            ('/', '/') => {
                while i < c.len() && at(i) != '\n' {
                    i += 1;
                }
                continue;
            }
            ('/', '*') => {
                i += 2;
                while i < c.len() && !(at(i) == '*' && at(i + 1) == '/') {
                    if at(i) == '\n' {
                        // kept, so a code piece's lines stay the file's lines
                        line += 1;
                        code.1.push('\n');
                    }
                    i += 1;
                }
                i += 2;
                continue;
            }
            // a character literal ('x', '\n', '"'); otherwise a lifetime, which stays code
            ('\'', '\\') => {
                i += 2;
                while i < c.len() && at(i) != '\'' {
                    i += 1;
                }
                i += 1;
                continue;
            }
            ('\'', _) if at(i + 2) == '\'' => {
                i += 3;
                continue;
            }
            ('r', '"' | '#') if !(at(i.wrapping_sub(1)).is_alphanumeric() || at(i.wrapping_sub(1)) == '_') => {
                let hashes = (i + 1..).take_while(|&j| at(j) == '#').count();
                if at(i + 1 + hashes) == '"' {
                    flush(&mut code, &mut out, line);
                    let closes = |k: usize| at(k) == '"' && (1..=hashes).all(|h| at(k + h) == '#');
                    let (start, start_line) = (i + 2 + hashes, line);
                    let mut k = start;
                    while k < c.len() && !closes(k) {
                        line += usize::from(at(k) == '\n');
                        k += 1;
                    }
                    out.push(Piece::Str(start_line, c[start..k.min(c.len())].iter().collect()));
                    i = k + 1 + hashes;
                    code.0 = line;
                    continue;
                }
            }
            ('"', _) => {
                flush(&mut code, &mut out, line);
                let (start_line, mut s) = (line, String::new());
                i += 1;
                while i < c.len() && at(i) != '"' {
                    if at(i) == '\\' {
                        s.push('\\');
                        i += 1;
                    }
                    line += usize::from(at(i) == '\n');
                    s.push(at(i));
                    i += 1;
                }
                out.push(Piece::Str(start_line, s));
                i += 1;
                code.0 = line;
                continue;
            }
            _ => {}
        }
        if at(i) == '\n' {
            line += 1;
        }
        code.1.push(at(i));
        i += 1;
    }
    flush(&mut code, &mut out, line);
    out
}

/// The lines of `src` whose code (not comments, not literals) holds `word` as a whole identifier.
pub fn lines_with_word(src: &str, word: &str) -> Vec<usize> {
    let mut lines = Vec::new();
    for p in pieces(src) {
        if let Piece::Code(start, code) = p {
            lines.extend(code.split('\n').enumerate().filter(|(_, l)| has_word(l, word)).map(|(n, _)| start + n));
        }
    }
    lines
}

/// Whether `code` holds `word` as a whole identifier.
pub fn has_word(code: &str, word: &str) -> bool {
    let ident = |ch: char| ch.is_alphanumeric() || ch == '_';
    code.match_indices(word).any(|(i, _)| {
        let before = code[..i].chars().next_back();
        let after = code[i + word.len()..].chars().next();
        !before.is_some_and(ident) && !after.is_some_and(ident)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn literals_and_code_are_told_from_comments() {
        let src = "// \"in a comment\" unsafe\nlet a = format!(\"{x}.tau[{}]\", i); let c = '\"'; let b = r#\"raw \"q\"\"#;\n/* unsafe \"no\" */ unsafe { f::<'a>() }";
        let p = pieces(src);
        let strs: Vec<_> =
            p.iter().filter_map(|p| if let Piece::Str(l, s) = p { Some((*l, s.as_str())) } else { None }).collect();
        assert_eq!(strs, vec![(2, "{x}.tau[{}]"), (2, "raw \"q\"")]);
        assert_eq!(lines_with_word(src, "unsafe"), vec![3]);
        assert_eq!(lines_with_word("/* a\nb */\n\nlet x = \"s\ns\";\nunsafe {}", "unsafe"), vec![6]);
        assert!(
            !has_word("unsafe_code", "unsafe")
                && !has_word("not_unsafe", "unsafe")
                && has_word("x; unsafe {", "unsafe")
        );
    }
}
