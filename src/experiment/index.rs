//! `index.html` beside `summary.md`: the summary and every figure on one self-contained page
//! (the figures inline, no network), for a browser instead of a Markdown viewer.

/// The page: `summary` (the Markdown `summary.md` writes: headings, paragraphs, pipe tables,
/// inline code) rendered, then each figure under its file name.
pub fn page(title: &str, summary: &str, figures: &[(&str, String)]) -> String {
    let mut body = String::new();
    let mut table: Vec<Vec<String>> = Vec::new();
    let flush = |table: &mut Vec<Vec<String>>, body: &mut String| {
        if table.is_empty() {
            return;
        }
        body.push_str("<table>\n");
        for (k, row) in table.iter().enumerate() {
            let cell = if k == 0 { "th" } else { "td" };
            body.push_str("<tr>");
            for c in row {
                body.push_str(&format!("<{cell}>{}</{cell}>", inline(c)));
            }
            body.push_str("</tr>\n");
        }
        body.push_str("</table>\n");
        table.clear();
    };
    for line in summary.lines() {
        let t = line.trim();
        if t.starts_with('|') {
            let cells: Vec<String> = t.trim_matches('|').split('|').map(|c| c.trim().to_string()).collect();
            // The separator row under a table's header.
            if !cells
                .iter()
                .all(|c| !c.is_empty() && c.chars().all(|ch| ch == '-' || ch == ':'))
            {
                table.push(cells);
            }
            continue;
        }
        flush(&mut table, &mut body);
        if let Some(h) = t.strip_prefix("## ") {
            body.push_str(&format!("<h2>{}</h2>\n", inline(h)));
        } else if let Some(h) = t.strip_prefix("# ") {
            body.push_str(&format!("<h1>{}</h1>\n", inline(h)));
        } else if !t.is_empty() {
            body.push_str(&format!("<p>{}</p>\n", inline(t)));
        }
    }
    flush(&mut table, &mut body);
    for (name, svg) in figures {
        let start = svg.find("<svg").unwrap_or(0);
        body.push_str(&format!(
            "<h2><a href=\"{0}\">{0}</a></h2>\n<div class=\"figure\">{1}</div>\n",
            escape(name),
            &svg[start..]
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>\nbody {{ font: 14px/1.45 system-ui, sans-serif; margin: 20px; color: #222; max-width: 1100px; }}\ntable {{ border-collapse: collapse; margin: 8px 0 16px; font-size: 13px; }}\nth, td {{ border: 1px solid #ccc; padding: 3px 8px; text-align: left; }}\nth {{ background: #f2f2f2; }}\ncode {{ background: #f4f4f4; padding: 0 3px; }}\n.figure svg {{ max-width: 100%; height: auto; }}\n</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        escape(title)
    )
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// Escaped text with `code` spans.
fn inline(s: &str) -> String {
    let mut out = String::new();
    for (k, part) in s.split('`').enumerate() {
        if k % 2 == 1 {
            out.push_str(&format!("<code>{}</code>", escape(part)));
        } else {
            out.push_str(&escape(part));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    #[test]
    fn tables_headings_and_code_are_rendered_and_text_is_escaped() {
        let page = super::page(
            "t",
            "# Experiment: a<b\n\nSome `code` & text.\n\n| a | b |\n|---|---|\n| 1 | <2> |\n",
            &[("f.svg", "<svg width=\"1\"></svg>".into())],
        );
        assert!(page.contains("<h1>Experiment: a&lt;b</h1>"), "{page}");
        assert!(page.contains("<p>Some <code>code</code> &amp; text.</p>"), "{page}");
        assert!(page.contains("<tr><th>a</th><th>b</th></tr>"), "{page}");
        assert!(page.contains("<tr><td>1</td><td>&lt;2&gt;</td></tr>"), "{page}");
        assert!(!page.contains("---"), "{page}");
        assert!(
            page.contains("<div class=\"figure\"><svg width=\"1\"></svg></div>"),
            "{page}"
        );
    }
}
