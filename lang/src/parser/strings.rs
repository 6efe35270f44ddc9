//! String expressions: literals (escapes interpreted here, not in the lexer), string
//! identifiers and the string functions `str vstr concat chr substr strupr strlwr`.

use super::{PResult, Parser, Value};
use crate::lexer::TokenKind;
use crate::source::Span;

const STRING_FUNCTIONS: [&str; 8] = [
    "str", "vstr", "concat", "chr", "substr", "strupr", "strlwr", "datetime",
];

/// Whether the next token starts a string expression.
pub(super) fn starts_string(p: &mut Parser) -> PResult<bool> {
    p.peek()?;
    let p = &*p;
    Ok(match &p.peeked().kind {
        TokenKind::Str(_) => true,
        TokenKind::Keyword(k) => STRING_FUNCTIONS.contains(k),
        TokenKind::Ident(n) if !p.symbols.is_other(n) => false,
        TokenKind::Ident(n) => match p.symbols.get(n) {
            Some(Value::Str(_)) => true,
            // An element of a string array; the whole array is not a string.
            Some(Value::Array(a)) => {
                p.stream
                    .raw_peek()
                    .is_some_and(|t| t.kind == TokenKind::Punct("["))
                    && matches!(a.sample(), Some(Value::Str(_)))
            }
            _ => false,
        },
        _ => false,
    })
}

pub(super) fn parse_string(p: &mut Parser) -> PResult<String> {
    let t = p.peek()?.clone();
    match &t.kind {
        TokenKind::Str(s) => {
            p.next()?;
            if !s.is_ascii() {
                let msg = "Non-ASCII character has been replaced by space character.";
                p.warn_possible_error(msg, t.span);
            }
            unescape(s).map_err(|m| p.error(m, t.span))
        }
        TokenKind::Keyword(k) if STRING_FUNCTIONS.contains(k) => {
            p.next()?;
            p.expect_punct("(")?;
            let s = p.nest(|p| string_function(p, k, t.span))?;
            p.expect_punct(")")?;
            Ok(s)
        }
        TokenKind::Ident(_) => match p.take_ident_value() {
            Ok(Value::Str(s)) => Ok(s),
            Ok(v) => {
                let msg = format!(
                    "Expected 'string expression', {} found instead",
                    super::describe::describe_value(&v)
                );
                Err(p.error(msg, t.span))
            }
            Err(e) => Err(e),
        },
        _ => Err(p.unexpected("string expression")),
    }
}

/// A string literal as the lexer kept it, with POV-Ray's escapes interpreted. Under
/// POV-Ray's default `charset ascii` every byte of a non-ASCII character in the source
/// becomes a space (`"é"` has length 2); `\uXXXX` gives any character.
pub(crate) fn unescape(raw: &str) -> Result<String, String> {
    let mut out = String::with_capacity(raw.len());
    let mut it = raw.chars();
    while let Some(c) = it.next() {
        if !c.is_ascii() {
            out.extend(std::iter::repeat_n(' ', c.len_utf8()));
            continue;
        }
        if c != '\\' {
            out.push(c);
            continue;
        }
        let e = it.next().unwrap_or('\\');
        out.push(match e {
            'a' => '\u{7}',
            'b' => '\u{8}',
            'f' => '\u{c}',
            'n' => '\n',
            'r' => '\r',
            't' => '\t',
            'v' => '\u{b}',
            '\\' => '\\',
            '\'' => '\'',
            '"' => '"',
            'u' => {
                let hex: String = it.by_ref().take(4).collect();
                u32::from_str_radix(&hex, 16)
                    .ok()
                    .and_then(char::from_u32)
                    .ok_or("Illegal Unicode escape sequence in string.")?
            }
            _ => return Err("Illegal escape sequence in string.".into()),
        });
    }
    Ok(out)
}

/// Text as POV-Ray writes it to the console or a file: characters beyond ASCII (from
/// `\u` escapes or `chr`) become spaces.
pub(crate) fn ascii_output(text: &str) -> std::borrow::Cow<'_, str> {
    if text.is_ascii() {
        return text.into();
    }
    let ascii = |c: char| if c.is_ascii() { c } else { ' ' };
    text.chars().map(ascii).collect::<String>().into()
}

/// C's `%*.*f` as POV-Ray's `str(value, width, precision)` uses it: a negative width pads
/// with zeros, a negative precision means 6.
pub(crate) fn format_float(v: f64, width: i64, precision: i64) -> String {
    let prec = if precision < 0 {
        6
    } else {
        precision.min(40) as usize
    };
    let w = width.unsigned_abs().min(200) as usize;
    if v.is_nan() {
        // glibc's spelling, sign included (x86's 0/0 is a negative NaN); never zero-padded.
        let nan = if v.is_sign_negative() { "-nan" } else { "nan" };
        format!("{nan:>w$}")
    } else if width < 0 && v.is_finite() {
        format!("{v:0w$.prec$}")
    } else {
        format!("{v:w$.prec$}")
    }
}

fn string_function(p: &mut Parser, k: &str, span: Span) -> PResult<String> {
    match k {
        "str" => {
            let v = p.float_arg()?;
            p.expect_punct(",")?;
            let w = p.float_arg()? as i64;
            p.expect_punct(",")?;
            let prec = p.float_arg()? as i64;
            Ok(format_float(v, w, prec))
        }
        "vstr" => {
            let n = (p.float_arg()? as i64).clamp(1, 5) as usize;
            p.expect_punct(",")?;
            // Unlike arithmetic promotion, a float fills only the first component here.
            let v = p.parse_full_numeric()?;
            p.expect_punct(",")?;
            let sep = p.parse_string()?;
            p.expect_punct(",")?;
            let w = p.float_arg()? as i64;
            p.expect_punct(",")?;
            let prec = p.float_arg()? as i64;
            let parts: Vec<String> = v.c[..n].iter().map(|&c| format_float(c, w, prec)).collect();
            Ok(parts.join(&sep))
        }
        "concat" => {
            let mut s = p.parse_string()?;
            while p.eat_punct(",")? {
                s.push_str(&p.parse_string()?);
            }
            Ok(s)
        }
        "chr" => {
            let c = p.float_arg()? as i64;
            let c = u32::try_from(c).ok().and_then(char::from_u32);
            c.map(String::from)
                .ok_or_else(|| p.error("Illegal character code in chr.", span))
        }
        "substr" => {
            let s = p.parse_string()?;
            p.expect_punct(",")?;
            let start = p.float_arg()? as i64;
            p.expect_punct(",")?;
            let len = p.float_arg()? as i64;
            let chars: Vec<char> = s.chars().collect();
            if start < 1 || len < 0 || (start - 1 + len) as usize > chars.len() {
                return Err(p.error("Invalid subscript in substr.", span));
            }
            Ok(chars[(start - 1) as usize..(start - 1 + len) as usize]
                .iter()
                .collect())
        }
        "strupr" => Ok(p.parse_string()?.to_uppercase()),
        "strlwr" => Ok(p.parse_string()?.to_lowercase()),
        "datetime" => {
            let days = p.float_arg()?;
            let fmt = if p.eat_punct(",")? {
                p.parse_string()?
            } else {
                super::datetime::DEFAULT_FORMAT.to_string()
            };
            Ok(super::datetime::format(days, &fmt))
        }
        _ => Err(p.error(
            format!("The function '{k}' is not supported by povrs."),
            span,
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn str_formats_like_printf() {
        assert_eq!(format_float(1.5, 5, 2), " 1.50");
        assert_eq!(format_float(2.0, -5, 1), "002.0");
        assert_eq!(format_float(0.25, 0, -1), "0.250000");
        assert_eq!(format_float(3.0, 0, 0), "3");
    }

    #[test]
    fn escapes() {
        assert_eq!(unescape(r"a\nb\\c\u0041").unwrap(), "a\nb\\cA");
        assert!(unescape(r"\q").is_err());
        assert_eq!(unescape("é\\u00e9").unwrap(), "  \u{e9}");
        assert_eq!(ascii_output("caf\u{e9}!"), "caf !");
    }
}
