//! `datetime(days [, format])`: days since 2000-01-01 00:00 UTC formatted with a
//! `strftime` subset (`%Y %y %m %d %e %H %M %S %j %a %A %b %B %%`).

const DAYS: [&str; 7] = [
    "Sunday",
    "Monday",
    "Tuesday",
    "Wednesday",
    "Thursday",
    "Friday",
    "Saturday",
];
const MONTHS: [&str; 12] = [
    "January",
    "February",
    "March",
    "April",
    "May",
    "June",
    "July",
    "August",
    "September",
    "October",
    "November",
    "December",
];

/// POV-Ray's default format.
pub(crate) const DEFAULT_FORMAT: &str = "%Y-%m-%d %H:%M:%SZ";

/// `(year, month 1-12, day 1-31)` of a day count since 1970-01-01 (proleptic Gregorian).
fn civil(days: i64) -> (i64, u32, u32) {
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = (doy - (153 * mp + 2) / 5 + 1) as u32;
    let m = if mp < 10 { mp + 3 } else { mp - 9 } as u32;
    (yoe + era * 400 + i64::from(m <= 2), m, d)
}

fn is_leap(y: i64) -> bool {
    (y % 4 == 0 && y % 100 != 0) || y % 400 == 0
}

/// Formats `days` (since 2000-01-01 UTC) with `fmt`.
pub(crate) fn format(days: f64, fmt: &str) -> String {
    let secs = (days * 86_400.0).round() as i64 + 946_684_800;
    let (day, sod) = (secs.div_euclid(86_400), secs.rem_euclid(86_400));
    let (y, m, d) = civil(day);
    let before: u32 = [
        31,
        if is_leap(y) { 29 } else { 28 },
        31,
        30,
        31,
        30,
        31,
        31,
        30,
        31,
        30,
    ]
    .iter()
    .take(m as usize - 1)
    .sum();
    let weekday = (day + 4).rem_euclid(7) as usize; // 1970-01-01 was a Thursday
    let mut out = String::new();
    let mut it = fmt.chars();
    while let Some(c) = it.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let part = match it.next() {
            Some('Y') => y.to_string(),
            Some('y') => format!("{:02}", y.rem_euclid(100)),
            Some('m') => format!("{m:02}"),
            Some('d') => format!("{d:02}"),
            Some('e') => format!("{d:2}"),
            Some('H') => format!("{:02}", sod / 3600),
            Some('M') => format!("{:02}", sod / 60 % 60),
            Some('S') => format!("{:02}", sod % 60),
            Some('j') => format!("{:03}", before + d),
            Some('a') => DAYS[weekday][..3].to_string(),
            Some('A') => DAYS[weekday].to_string(),
            Some('b') => MONTHS[m as usize - 1][..3].to_string(),
            Some('B') => MONTHS[m as usize - 1].to_string(),
            Some('%') => "%".to_string(),
            Some(other) => format!("%{other}"),
            None => "%".to_string(),
        };
        out.push_str(&part);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_povray() {
        assert_eq!(format(0.0, DEFAULT_FORMAT), "2000-01-01 00:00:00Z");
        assert_eq!(
            format(1.5, "%Y/%m/%d %H:%M:%S %j %a %b"),
            "2000/01/02 12:00:00 002 Sun Jan"
        );
        assert_eq!(format(8766.25, DEFAULT_FORMAT), "2024-01-01 06:00:00Z");
    }
}
