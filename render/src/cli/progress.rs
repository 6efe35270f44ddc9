//! Render progress on stderr (`--progress`): by default a bar, redrawn in place, only when
//! stderr is a terminal; with `--progress json` one line per finished row or block,
//! `{"event": "progress", "done": 3, "total": 24}`, for tools that drive `povrs`.

use super::options::Progress;
use crate::progress::ProgressHook;
use std::io::{IsTerminal as _, Write as _};

const BAR_WIDTH: u64 = 40;

/// The hook for `mode`, or `None` when nothing is to be shown.
pub fn hook(mode: Progress) -> Option<ProgressHook> {
    match mode {
        Progress::Json => Some(ProgressHook::new(|done, total| {
            write_stderr(&json_line(done, total))
        })),
        Progress::Auto if std::io::stderr().is_terminal() => {
            Some(ProgressHook::new(|done, total| {
                // Redraw only when the bar changes, and finish the line at the end.
                if percent(done - 1, total) != percent(done, total) || done == total {
                    write_stderr(&bar(done, total));
                }
            }))
        }
        Progress::Auto | Progress::None => None,
    }
}

fn percent(done: u64, total: u64) -> u64 {
    (100 * done).checked_div(total).unwrap_or(100)
}

pub fn json_line(done: u64, total: u64) -> String {
    format!("{{\"event\": \"progress\", \"done\": {done}, \"total\": {total}}}\n")
}

/// `\r[#####-----]  50%`, with a newline once everything is done.
pub fn bar(done: u64, total: u64) -> String {
    let filled = (BAR_WIDTH * done).checked_div(total).unwrap_or(BAR_WIDTH);
    let end = if done >= total { "\n" } else { "" };
    format!(
        "\r[{}{}] {:>3}%{end}",
        "#".repeat(filled as usize),
        "-".repeat((BAR_WIDTH - filled.min(BAR_WIDTH)) as usize),
        percent(done, total)
    )
}

fn write_stderr(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bar_and_json_lines() {
        assert_eq!(
            json_line(1, 4),
            "{\"event\": \"progress\", \"done\": 1, \"total\": 4}\n"
        );
        let half = bar(2, 4);
        assert!(half.starts_with('\r') && half.ends_with(" 50%"), "{half:?}");
        assert_eq!(half.matches('#').count(), 20);
        assert!(bar(4, 4).ends_with("100%\n"));
        assert!(hook(Progress::None).is_none());
    }
}
