//! The BVH grammar: `HIERARCHY`, one `ROOT` with nested `JOINT` and `End Site` blocks (each
//! with `OFFSET` and, but for end sites, `CHANNELS`, in either order), then `MOTION`,
//! `Frames:`, `Frame Time:` and one line of values per frame. Keywords are read without regard
//! to case; lines may end in CRLF or LF.

use glam::Vec3;

use super::capture::{Bvh, BvhError, BvhProblem, Channel, Joint};

/// Most joints (end sites included) this reader takes.
const MAX_JOINTS: usize = 10_000;
/// Most frames this reader takes.
const MAX_FRAMES: usize = 10_000_000;
/// Deepest nesting of joints (the root has depth 1, an end site counts): the default
/// `max_depth` of a rig, as each joint makes at most one bone below the root's handle.
/// Checked as each block opens, so that no deeper file is read further (the reader recurses
/// once a level).
pub const MAX_JOINT_DEPTH: usize = 64;

/// A word of the hierarchy with its 1-based line.
#[derive(Clone, Copy, Debug)]
struct Token<'a> {
    line: usize,
    text: &'a str,
}

/// Splits the text before `MOTION` into words, `{` and `}` apart even when written against a
/// word. Returns the words and the line index (0-based) of the `MOTION` line, if any.
fn tokens<'a>(lines: &[&'a str]) -> (Vec<Token<'a>>, Option<usize>) {
    let mut out = Vec::new();
    for (i, line) in lines.iter().enumerate() {
        let mut words = line.split_whitespace().peekable();
        if words.peek().is_some_and(|w| w.eq_ignore_ascii_case("MOTION")) {
            return (out, Some(i));
        }
        for word in words {
            let mut rest = word;
            while !rest.is_empty() {
                let cut = rest.find(['{', '}']).unwrap_or(rest.len());
                let (head, tail) = if cut == 0 {
                    rest.split_at(1)
                } else {
                    rest.split_at(cut)
                };
                out.push(Token {
                    line: i + 1,
                    text: head,
                });
                rest = tail;
            }
        }
    }
    (out, None)
}

struct Cursor<'a> {
    tokens: Vec<Token<'a>>,
    at: usize,
    /// The line to name when the tokens run out.
    last_line: usize,
}

impl<'a> Cursor<'a> {
    fn peek(&self) -> Option<Token<'a>> {
        self.tokens.get(self.at).copied()
    }

    fn next(&mut self, expected: &'static str) -> Result<Token<'a>, BvhError> {
        let t = self.peek().ok_or_else(|| {
            BvhError::new(
                self.last_line,
                BvhProblem::Expected {
                    expected,
                    found: "end of file".into(),
                },
            )
        })?;
        self.at += 1;
        Ok(t)
    }

    fn keyword(&mut self, word: &'static str, expected: &'static str) -> Result<Token<'a>, BvhError> {
        let t = self.next(expected)?;
        if t.text.eq_ignore_ascii_case(word) {
            Ok(t)
        } else {
            Err(found(t, expected))
        }
    }

    fn number(&mut self, what: &'static str) -> Result<f32, BvhError> {
        let t = self.next(what)?;
        number(t.text, what).map_err(|p| BvhError::new(t.line, p))
    }

    /// The rest of the keyword's line, up to a `{`: a name may hold spaces.
    fn name(&mut self, keyword: Token<'a>) -> Result<String, BvhError> {
        let mut words = Vec::new();
        while let Some(t) = self.peek() {
            if t.line != keyword.line || t.text == "{" {
                break;
            }
            words.push(t.text);
            self.at += 1;
        }
        if words.is_empty() {
            return Err(BvhError::new(
                keyword.line,
                BvhProblem::Expected {
                    expected: "a joint name",
                    found: "the end of the line".into(),
                },
            ));
        }
        Ok(words.join(" "))
    }
}

fn found(t: Token<'_>, expected: &'static str) -> BvhError {
    BvhError::new(
        t.line,
        BvhProblem::Expected {
            expected,
            found: format!("\"{}\"", t.text),
        },
    )
}

fn number(text: &str, what: &'static str) -> Result<f32, BvhProblem> {
    match text.parse::<f32>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(BvhProblem::BadNumber {
            what,
            found: text.to_string(),
        }),
    }
}

fn channel(text: &str) -> Option<Channel> {
    const NAMES: [(&str, Channel); 6] = [
        ("Xposition", Channel::Xposition),
        ("Yposition", Channel::Yposition),
        ("Zposition", Channel::Zposition),
        ("Xrotation", Channel::Xrotation),
        ("Yrotation", Channel::Yrotation),
        ("Zrotation", Channel::Zrotation),
    ];
    NAMES
        .iter()
        .find(|(n, _)| n.eq_ignore_ascii_case(text))
        .map(|&(_, c)| c)
}

/// Reads one joint's block after its name: `{`, then its fields and children, then `}`.
fn block(
    c: &mut Cursor<'_>,
    joints: &mut Vec<Joint>,
    me: usize,
    depth: usize,
    channels: &mut usize,
) -> Result<(), BvhError> {
    c.keyword("{", "\"{\"")?;
    let (mut offset, mut has_channels) = (false, false);
    loop {
        let t = c.next("OFFSET, CHANNELS, JOINT, End Site or \"}\"")?;
        let word = t.text.to_ascii_uppercase();
        match word.as_str() {
            "}" => break,
            "OFFSET" => {
                if offset {
                    return Err(BvhError::new(t.line, BvhProblem::Twice("OFFSET")));
                }
                offset = true;
                let v = Vec3::new(
                    c.number("OFFSET x")?,
                    c.number("OFFSET y")?,
                    c.number("OFFSET z")?,
                );
                joints[me].offset = v;
            }
            "CHANNELS" if !joints[me].end_site => {
                if has_channels {
                    return Err(BvhError::new(t.line, BvhProblem::Twice("CHANNELS")));
                }
                has_channels = true;
                let n = c.next("a channel count")?;
                let count = n.text.parse::<usize>().ok().filter(|&k| k <= 6).ok_or_else(|| {
                    BvhError::new(
                        n.line,
                        BvhProblem::Expected {
                            expected: "a channel count from 0 to 6",
                            found: format!("\"{}\"", n.text),
                        },
                    )
                })?;
                joints[me].first_channel = *channels;
                for _ in 0..count {
                    let ct = c.next("a channel name")?;
                    let ch = channel(ct.text).ok_or_else(|| {
                        BvhError::new(ct.line, BvhProblem::UnknownChannel(ct.text.to_string()))
                    })?;
                    joints[me].channels.push(ch);
                }
                *channels += count;
            }
            "JOINT" if !joints[me].end_site => {
                let name = c.name(t)?;
                child(c, joints, me, name, false, (t.line, depth + 1), channels)?;
            }
            "END" if !joints[me].end_site => {
                c.keyword("Site", "\"Site\" after \"End\"")?;
                let name = format!("{}_end", joints[me].name);
                child(c, joints, me, name, true, (t.line, depth + 1), channels)?;
            }
            _ => {
                let expected = if joints[me].end_site {
                    "OFFSET or \"}\" in an End Site"
                } else {
                    "OFFSET, CHANNELS, JOINT, End Site or \"}\""
                };
                return Err(found(t, expected));
            }
        }
    }
    Ok(())
}

fn child(
    c: &mut Cursor<'_>,
    joints: &mut Vec<Joint>,
    parent: usize,
    name: String,
    end_site: bool,
    (line, depth): (usize, usize),
    channels: &mut usize,
) -> Result<(), BvhError> {
    if depth > MAX_JOINT_DEPTH {
        return Err(BvhError::new(
            line,
            BvhProblem::TooMany {
                what: "the depth of the joint hierarchy",
                max: MAX_JOINT_DEPTH,
            },
        ));
    }
    if joints.len() >= MAX_JOINTS {
        return Err(BvhError::new(
            line,
            BvhProblem::TooMany {
                what: "the number of joints",
                max: MAX_JOINTS,
            },
        ));
    }
    if !end_site && joints.iter().any(|j| j.name == name) {
        return Err(BvhError::new(line, BvhProblem::DuplicateName(name)));
    }
    joints.push(Joint {
        name,
        parent: Some(parent),
        offset: Vec3::ZERO,
        channels: Vec::new(),
        first_channel: *channels,
        end_site,
    });
    let me = joints.len() - 1;
    block(c, joints, me, depth, channels)
}

/// The words of a header line after its label (`Frames:` or `Frame Time:`), checked.
fn header<'a>(
    lines: &[&'a str],
    i: usize,
    label: &[&str],
    expected: &'static str,
) -> Result<&'a str, BvhError> {
    let line = lines.get(i).copied().unwrap_or("");
    let mut words = line.split_whitespace();
    let ok = label
        .iter()
        .all(|l| words.next().is_some_and(|w| w.eq_ignore_ascii_case(l)));
    let value = words.next();
    match (ok, value) {
        (true, Some(v)) => Ok(v),
        _ => Err(BvhError::new(
            i + 1,
            BvhProblem::Expected {
                expected,
                found: if i < lines.len() {
                    format!("\"{}\"", line.trim())
                } else {
                    "end of file".into()
                },
            },
        )),
    }
}

impl Bvh {
    /// Parses BVH text (CRLF or LF line ends).
    ///
    /// # Errors
    /// A [`BvhError`] naming the line of the first fault.
    pub fn parse(text: &str) -> Result<Bvh, BvhError> {
        parse(text)
    }
}

fn parse(text: &str) -> Result<Bvh, BvhError> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines: Vec<&str> = text.lines().collect();
    let (tokens, motion) = tokens(&lines);
    let mut c = Cursor {
        tokens,
        at: 0,
        last_line: motion.map_or(lines.len().max(1), |m| m + 1),
    };
    c.keyword("HIERARCHY", "HIERARCHY")?;
    let root = c.keyword("ROOT", "ROOT")?;
    let name = c.name(root)?;
    let mut joints = vec![Joint {
        name,
        parent: None,
        offset: Vec3::ZERO,
        channels: Vec::new(),
        first_channel: 0,
        end_site: false,
    }];
    let mut channels = 0usize;
    block(&mut c, &mut joints, 0, 1, &mut channels)?;
    if let Some(t) = c.peek() {
        return Err(found(t, "MOTION after the ROOT's block (one root per file)"));
    }
    let m = motion.ok_or_else(|| {
        BvhError::new(
            lines.len().max(1),
            BvhProblem::Expected {
                expected: "MOTION",
                found: "end of file".into(),
            },
        )
    })?;

    let frames_text = header(&lines, m + 1, &["Frames:"], "\"Frames: N\"")?;
    let frames = frames_text.parse::<usize>().map_err(|_| {
        BvhError::new(
            m + 2,
            BvhProblem::Expected {
                expected: "a whole number of frames",
                found: format!("\"{frames_text}\""),
            },
        )
    })?;
    if frames > MAX_FRAMES {
        return Err(BvhError::new(
            m + 2,
            BvhProblem::TooMany {
                what: "the number of frames",
                max: MAX_FRAMES,
            },
        ));
    }
    let time_text = header(&lines, m + 2, &["Frame", "Time:"], "\"Frame Time: SECONDS\"")?;
    let frame_time = number(time_text, "Frame Time").map_err(|p| BvhError::new(m + 3, p))?;
    if frame_time <= 0.0 {
        return Err(BvhError::new(m + 3, BvhProblem::FrameTime(frame_time)));
    }

    let mut values = Vec::with_capacity(frames.saturating_mul(channels).min(1 << 24));
    let mut count = 0usize;
    for (i, line) in lines.iter().enumerate().skip(m + 3) {
        if line.trim().is_empty() {
            continue;
        }
        if count == frames {
            return Err(BvhError::new(
                i + 1,
                BvhProblem::FrameCount {
                    expected: frames,
                    found: frames + 1,
                },
            ));
        }
        let before = values.len();
        for word in line.split_whitespace() {
            values.push(number(word, "a channel value").map_err(|p| BvhError::new(i + 1, p))?);
        }
        let found = values.len() - before;
        if found != channels {
            return Err(BvhError::new(
                i + 1,
                BvhProblem::FrameLength {
                    frame: count,
                    found,
                    expected: channels,
                },
            ));
        }
        count += 1;
    }
    if count != frames {
        return Err(BvhError::new(
            lines.len().max(1),
            BvhProblem::FrameCount {
                expected: frames,
                found: count,
            },
        ));
    }
    Ok(Bvh {
        joints,
        channels,
        frame_time,
        frame_time_line: m + 3,
        values,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    const TINY: &str = "HIERARCHY\nROOT a\n{\n OFFSET 0 0 0\n CHANNELS 3 Xposition Yposition Zposition\n \
        JOINT b\n {\n  OFFSET 0 -1 0\n  CHANNELS 1 Zrotation\n  End Site\n  {\n   OFFSET 0 -1 0\n  }\n }\n}\n\
        MOTION\nFrames: 1\nFrame Time: 0.1\n0 0 0 90\n";

    #[test]
    fn reads_a_tiny_file() {
        let b = parse(TINY).unwrap();
        assert_eq!(b.joints().len(), 3);
        assert_eq!(b.joints()[2].name, "b_end");
        assert_eq!(b.channel_count(), 4);
        assert_eq!(b.frame(0), &[0.0, 0.0, 0.0, 90.0]);
    }

    #[test]
    fn errors_name_the_line() {
        let bad = TINY.replace("Zrotation", "Zrotashun");
        let e = parse(&bad).unwrap_err();
        assert_eq!(e.line, 9);
        assert!(e.to_string().contains("Zrotashun"), "{e}");
        let short = TINY.replace("0 0 0 90", "0 0 90");
        let e = parse(&short).unwrap_err();
        assert_eq!(
            (e.line, e.problem.clone()),
            (
                19,
                BvhProblem::FrameLength {
                    frame: 0,
                    found: 3,
                    expected: 4
                }
            )
        );
        let e = parse(&TINY.replace("Frames: 1", "Frames: 2")).unwrap_err();
        assert!(
            matches!(
                e.problem,
                BvhProblem::FrameCount {
                    expected: 2,
                    found: 1
                }
            ),
            "{e}"
        );
        let e = parse(&TINY.replace("OFFSET 0 -1 0\n  CHANNELS", "OFFSET 0 x 0\n  CHANNELS")).unwrap_err();
        assert_eq!(e.line, 8, "{e}");
        let e = parse(&TINY.replace("}\nMOTION", "MOTION")).unwrap_err();
        assert!(e.to_string().contains("end of file"), "{e}");
    }
}
