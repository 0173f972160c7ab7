//! Making parser messages useful: the dotted field name of an offset, "did you mean …?",
//! and short excerpts of user text.

/// The dotted field name (`render.width`, `bubble[2].radius`) of the `key = value` line
/// that holds byte `offset`, found from the text itself (serde's type errors do not say).
pub(super) fn field_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next()?;
    let key = line.split_once('=')?.0.trim();
    if key.is_empty() || key.starts_with('[') {
        return None;
    }
    // The table: the last header before this line; arrays of tables get their index.
    let mut table = String::new();
    let mut counts = std::collections::HashMap::new();
    for l in text[..line_start].lines() {
        let l = l.trim();
        if let Some(name) = l.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
            let n = counts.entry(name.trim().to_string()).or_insert(0usize);
            table = format!("{}[{}].", name.trim(), *n);
            *n += 1;
        } else if let Some(name) = l.strip_prefix('[').and_then(|r| r.split(']').next()) {
            table = format!("{}.", name.trim());
        }
    }
    Some(format!("{table}{key}"))
}

/// The dotted name (`bubble[2]`, `camera`) of the table whose `[header]` line holds
/// byte `offset`.
pub(super) fn table_at(text: &str, offset: usize) -> Option<String> {
    let offset = offset.min(text.len());
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line = text[line_start..].lines().next()?.trim();
    if let Some(name) = line.strip_prefix("[[").and_then(|r| r.split("]]").next()) {
        let name = name.trim();
        let before = text[..line_start]
            .lines()
            .filter(|l| {
                l.trim()
                    .strip_prefix("[[")
                    .and_then(|r| r.split("]]").next())
                    .map(str::trim)
                    == Some(name)
            })
            .count();
        Some(format!("{name}[{before}]"))
    } else {
        line.strip_prefix('[')
            .and_then(|r| r.split(']').next())
            .map(|n| n.trim().to_string())
    }
}

/// Adds "did you mean …?" to serde's "unknown field `x`, expected one of `a`, `b`".
pub(super) fn with_suggestion(message: &str) -> String {
    let quoted = |s: &str| -> Vec<String> {
        s.split('`')
            .skip(1)
            .step_by(2)
            .map(str::to_string)
            .collect()
    };
    let Some(rest) = message.strip_prefix("unknown field ") else {
        return message.to_string();
    };
    let names = quoted(rest);
    let Some((unknown, expected)) = names.split_first() else {
        return message.to_string();
    };
    let best = expected
        .iter()
        .map(|e| (edit_distance(unknown, e), e))
        .min();
    match best {
        Some((d, e)) if d <= 2 || (d <= 3 && unknown.len() > 8) => {
            format!("{message}; did you mean `{e}`?")
        }
        _ => message.to_string(),
    }
}

/// Shortens every backtick-quoted span of a parser message to an excerpt (serde quotes
/// the offending value whole: a megabyte string would be echoed back in full).
pub(super) fn shorten_quoted(message: &str) -> String {
    message
        .split('`')
        .enumerate()
        .map(|(i, part)| {
            if i % 2 == 1 {
                framework::input_file::excerpt(part)
            } else {
                part.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("`")
}

/// Levenshtein distance (small strings only).
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + (ca != cb) as usize).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}
