use super::CampaignError;
use crate::identify::{IdentifyOptions, Objective, Pairing};
use crate::model::RotorPoint;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// A test campaign file (see the README): the rotor, the measuring points, the recordings and
/// what to identify.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CampaignSpec {
    #[serde(default)]
    /// Shown in the report's title.
    pub name: String,
    /// The rotor file, relative to the campaign file.
    pub rotor: String,
    /// Overrides of the rotor file, as `--set`.
    #[serde(default)]
    pub set: BTreeMap<String, f64>,
    /// Measuring points: name → position on the shaft, m from its left end, or a point on a
    /// sleeve (`{ body = "armature", x = 1.57 }`, x also from the shaft's left end).
    #[serde(default)]
    pub points: BTreeMap<String, PointSpec>,
    /// The recordings, one per hit point (or more).
    pub recordings: Vec<RecordingSpec>,
    #[serde(default)]
    /// `[signal]`: the signal chain's settings for every recording.
    pub signal: SignalSpec,
    /// `[identify]`: the parameters to fit, if any.
    pub identify: Option<IdentifySpec>,
    /// `condition = { angle_deg = 90, support = "free" }`: how this test of the rotor differs
    /// from its others (for `diagnose`).
    #[serde(default)]
    pub condition: Condition,
}

/// How a test of the rotor was done (paper section 6: angular positions, supports).
#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize, serde::Serialize)]
#[serde(deny_unknown_fields)]
pub struct Condition {
    /// The rotor's angular position about its axis, degrees.
    pub angle_deg: Option<f64>,
    /// How it was supported.
    pub support: Option<Support>,
}

/// `support`: how the rotor was held in a test.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Support {
    /// Suspended free-free.
    Free,
    /// On its bearings.
    Bearings,
}

/// A `[points]` entry.
#[derive(Debug, Clone, PartialEq)]
pub enum PointSpec {
    /// On the shaft, m from its left end.
    Shaft(f64),
    /// On a body: `body = "shaft"` or a sleeve's name, `x` m from the shaft's left end.
    On {
        /// `shaft`, or the name of a `[[sleeves]]` entry.
        body: String,
        /// Position, m from the shaft's left end.
        x: f64,
    },
}

/// What a `[points]` entry may be, for the message when it is something else.
const POINT_FORMS: &str = "a position on the shaft in m from its left end (a number, e.g. `A = 1.57`) or a table `{ body = \"armature\", x = 1.57 }` (body `shaft` or a sleeve's name, x in m from the shaft's left end)";

impl<'de> Deserialize<'de> for PointSpec {
    /// By hand rather than `untagged`, whose error ("did not match any variant") says
    /// neither what a point may be nor what was found.
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(PointVisitor)
    }
}

struct PointVisitor;

/// The table form, its keys checked.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PointOn {
    body: String,
    x: f64,
}

impl<'de> serde::de::Visitor<'de> for PointVisitor {
    type Value = PointSpec;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(POINT_FORMS)
    }
    fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<PointSpec, E> {
        Ok(PointSpec::Shaft(v))
    }
    fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<PointSpec, E> {
        Ok(PointSpec::Shaft(v as f64))
    }
    fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<PointSpec, E> {
        Ok(PointSpec::Shaft(v as f64))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<PointSpec, A::Error> {
        let on = PointOn::deserialize(serde::de::value::MapAccessDeserializer::new(map))?;
        Ok(PointSpec::On {
            body: on.body,
            x: on.x,
        })
    }
}

impl PointSpec {
    /// The point on the rotor.
    pub fn rotor_point(&self) -> RotorPoint {
        match self {
            PointSpec::Shaft(x) => RotorPoint::shaft(*x),
            PointSpec::On { body, x } if body == "shaft" => RotorPoint::shaft(*x),
            PointSpec::On { body, x } => RotorPoint::sleeve(body.clone(), *x),
        }
    }
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
/// `[[recordings]]`: one recording and where it was hit and measured.
pub struct RecordingSpec {
    /// Relative to the campaign file.
    pub file: String,
    /// Excitation point (a name under `[points]`).
    pub hit: String,
    /// Response points: one (`"C"`, the first response channel's), one per response channel
    /// in order (`["C", "D"]`), or by channel name (`[{ channel = "acc_y", point = "D" }]`).
    pub response: Responses,
    /// The force channel by name or index, or `none` (default: recognised by name or pulses).
    pub force_channel: Option<String>,
    #[serde(default)]
    /// The response channels (default: every other channel).
    pub response_channel: Vec<String>,
    /// Sample rate, Hz, for a file that does not state it.
    pub sample_rate: Option<f64>,
}

/// A recording's `response`: where its response channels were measured.
#[derive(Debug, Clone, PartialEq)]
pub enum Responses {
    /// One point, the first response channel's (further channels have none).
    One(String),
    /// A point per response channel.
    Each(Vec<ResponseEntry>),
}

/// One entry of a `response` list.
#[derive(Debug, Clone, PartialEq)]
pub enum ResponseEntry {
    /// The point of the response channel at this place in the list.
    Point(String),
    /// The point of the channel of this name.
    Channel {
        /// The channel as the file names it (case-insensitive).
        channel: String,
        /// Its point (a name under `[points]`).
        point: String,
    },
}

/// What a `response` may be, for the message when it is something else.
const RESPONSE_FORMS: &str = "a point (`response = \"C\"`), a point per response channel in order (`response = [\"C\", \"D\"]`) or by channel name (`response = [{ channel = \"acc_y\", point = \"D\" }]`)";

/// The table form of a list entry, its keys checked.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ChannelPoint {
    channel: String,
    point: String,
}

/// By hand rather than `untagged`, whose error ("data did not match any variant of untagged
/// enum") says neither what a response may be nor what was found.
struct ResponsesVisitor;

impl<'de> serde::de::Visitor<'de> for ResponsesVisitor {
    type Value = Responses;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        f.write_str(RESPONSE_FORMS)
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<Responses, E> {
        Ok(Responses::One(v.to_string()))
    }
    fn visit_seq<A: serde::de::SeqAccess<'de>>(self, mut seq: A) -> Result<Responses, A::Error> {
        let mut entries = Vec::new();
        while let Some(e) = seq.next_element::<ResponseEntry>()? {
            entries.push(e);
        }
        Ok(Responses::Each(entries))
    }
}

impl<'de> Deserialize<'de> for Responses {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(ResponsesVisitor)
    }
}

struct EntryVisitor;

impl<'de> serde::de::Visitor<'de> for EntryVisitor {
    type Value = ResponseEntry;

    fn expecting(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        write!(f, "a list entry of {RESPONSE_FORMS}")
    }
    fn visit_str<E: serde::de::Error>(self, v: &str) -> Result<ResponseEntry, E> {
        Ok(ResponseEntry::Point(v.to_string()))
    }
    fn visit_map<A: serde::de::MapAccess<'de>>(self, map: A) -> Result<ResponseEntry, A::Error> {
        let c = ChannelPoint::deserialize(serde::de::value::MapAccessDeserializer::new(map))?;
        Ok(ResponseEntry::Channel {
            channel: c.channel,
            point: c.point,
        })
    }
}

impl<'de> Deserialize<'de> for ResponseEntry {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_any(EntryVisitor)
    }
}

impl ResponseEntry {
    /// The point's name.
    pub fn point(&self) -> &str {
        match self {
            ResponseEntry::Point(p) | ResponseEntry::Channel { point: p, .. } => p,
        }
    }
}

impl Responses {
    /// Every point named, in the file's order.
    pub fn points(&self) -> Vec<&str> {
        match self {
            Responses::One(p) => vec![p.as_str()],
            Responses::Each(e) => e.iter().map(ResponseEntry::point).collect(),
        }
    }

    /// The first point (the recording's in one-line messages).
    pub fn first(&self) -> &str {
        self.points().first().copied().unwrap_or("")
    }

    /// The channels a list of `{ channel = … }` entries names, in order: the recording's
    /// response channels where `response_channel` does not list them (empty where any entry
    /// is a bare point, which counts the file's response channels by order).
    pub fn named_channels(&self) -> Vec<&str> {
        match self {
            Responses::One(_) => Vec::new(),
            Responses::Each(e) => e
                .iter()
                .map(|r| match r {
                    ResponseEntry::Channel { channel, .. } => Some(channel.as_str()),
                    ResponseEntry::Point(_) => None,
                })
                .collect::<Option<Vec<_>>>()
                .unwrap_or_default(),
        }
    }

    /// The point of response channel `channel` (named so in the file), the `index`-th of the
    /// recording's response channels; `None` where the list gives it none.
    pub fn point_of(&self, index: usize, channel: &str) -> Option<&str> {
        match self {
            Responses::One(p) => (index == 0).then_some(p.as_str()),
            Responses::Each(e) => {
                let by_name = e.iter().find_map(|r| match r {
                    ResponseEntry::Channel { channel: c, point }
                        if c.eq_ignore_ascii_case(channel) =>
                    {
                        Some(point.as_str())
                    }
                    _ => None,
                });
                by_name.or_else(|| match e.get(index) {
                    Some(ResponseEntry::Point(p)) => Some(p.as_str()),
                    _ => None,
                })
            }
        }
    }
}

impl std::fmt::Display for Responses {
    /// `C`, or `C, D` for a list.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.points().join(", "))
    }
}

impl serde::Serialize for Responses {
    /// A string for one point, a list of the points for several.
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        match self {
            Responses::One(p) => s.serialize_str(p),
            Responses::Each(_) => self.points().serialize(s),
        }
    }
}

#[derive(Debug, Clone, Default, Deserialize)]
#[serde(deny_unknown_fields)]
/// `[signal]`: band and peak settings shared by the recordings.
pub struct SignalSpec {
    /// Lower end of the band searched for peaks, Hz.
    pub fmin: Option<f64>,
    /// Upper end of the band, Hz (default: where the force spectrum has fallen 20 dB).
    pub fmax: Option<f64>,
    /// Keep the N strongest modes.
    pub count: Option<usize>,
    /// Least prominence of a peak over its flanking minima, dB.
    pub min_prominence: Option<f64>,
    /// Least height of a peak above the noise floor, dB.
    pub min_height: Option<f64>,
    /// End value of the exponential response window (default 0.05).
    pub exp_end: Option<f64>,
    /// How the measured modes are found (default `lscf`).
    #[serde(default)]
    pub method: EstimationMethod,
}

impl SignalSpec {
    /// The first key outside the range its command-line flag accepts (`--fmin`, `--fmax`,
    /// `--count`, `--exp-end`, `--min-height`, `--min-prominence`), said as `signal.KEY:
    /// expected …, found …`; `None` when every key is usable. A campaign is checked as its
    /// flags are: a band of −5 Hz must not run to "0 modes measured" with exit 0.
    fn problem(&self) -> Option<String> {
        for (key, v) in [("fmin", self.fmin), ("fmax", self.fmax)] {
            match v {
                Some(f) if !(f.is_finite() && f >= 0.0) => {
                    return Some(format!(
                        "signal.{key}: expected a frequency of at least 0 Hz, found {f}"
                    ))
                }
                _ => {}
            }
        }
        if let (Some(a), Some(b)) = (self.fmin, self.fmax) {
            if a >= b {
                return Some(format!(
                    "signal.fmin: expected below signal.fmax ({b} Hz), found {a} Hz"
                ));
            }
        }
        if self.count == Some(0) {
            return Some("signal.count: expected at least 1 mode, found 0".into());
        }
        if let Some(e) = self.exp_end {
            if !(e > 0.0 && e <= 1.0) {
                return Some(format!(
                    "signal.exp_end: expected a fraction in (0, 1], found {e}"
                ));
            }
        }
        for (key, v) in [
            ("min_height", self.min_height),
            ("min_prominence", self.min_prominence),
        ] {
            match v {
                Some(d) if !d.is_finite() => {
                    return Some(format!(
                        "signal.{key}: expected a finite number of dB, found {d}"
                    ))
                }
                _ => {}
            }
        }
        None
    }
}

/// `[signal] method`: how a campaign's measured modes are found.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Deserialize, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum EstimationMethod {
    /// The modal estimator on every FRF of the campaign together: poles by LSCF over model
    /// orders, stabilized and refined, shapes at the points by LSFD ([`crate::modal`]).
    #[default]
    Lscf,
    /// The peak picker, one mode at a time per recording, the peaks combined across them.
    Peak,
}

#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
/// `[identify]`: the paper's section 5 on this campaign's measured frequencies.
pub struct IdentifySpec {
    /// Dotted paths of the rotor-file numbers to identify.
    pub free: Vec<String>,
    /// path → [lower, upper] in the rotor file's units.
    #[serde(default)]
    pub bounds: BTreeMap<String, [f64; 2]>,
    #[serde(default = "default_starts")]
    /// Number of starts of the multi-start fit.
    pub starts: usize,
    /// What is minimised (default `frequency+shape` where the campaign has shapes at its
    /// points, else `frequency`).
    #[serde(default)]
    pub objective: Option<Objective>,
    /// How measured and model modes are paired (default `mac` where the campaign has shapes
    /// at its points, else `order`).
    #[serde(default)]
    pub pairing: Option<Pairing>,
    /// With `objective = "frequency+shape"`: the weight of the shape residuals against the
    /// relative frequency errors (σ_frequency/σ_shape; default 1).
    pub shape_weight: Option<f64>,
}

fn default_starts() -> usize {
    IdentifyOptions::default().starts
}

impl CampaignSpec {
    /// The `[points]` on the rotor, by name.
    pub fn rotor_points(&self) -> BTreeMap<String, RotorPoint> {
        self.points
            .iter()
            .map(|(k, v)| (k.clone(), v.rotor_point()))
            .collect()
    }

    /// Each recording's hit and response points: named in `[points]` (where it has any), a
    /// response list neither empty nor naming a point twice.
    fn check_recordings(&self, p: &str) -> Result<(), CampaignError> {
        // The FRFs are keyed by their recording: one file listed for two hits would silently
        // lose one of its points.
        fn same_file(a: &str) -> Vec<std::path::Component<'_>> {
            Path::new(a)
                .components()
                .filter(|c| !matches!(c, std::path::Component::CurDir))
                .collect()
        }
        for (i, r) in self.recordings.iter().enumerate() {
            if let Some(k) =
                (0..i).find(|&k| same_file(&self.recordings[k].file) == same_file(&r.file))
            {
                return Err(CampaignError::Invalid {
                    path: p.to_string(),
                    message: format!("recordings[{i}].file: expected each recording once, found \"{}\" again (it is recordings[{k}] already)", r.file),
                });
            }
            if matches!(&r.response, Responses::Each(e) if e.is_empty()) {
                return Err(CampaignError::Invalid {
                path: p.to_string(),
                message: format!("recordings[{i}].response: expected a point or a list of points, found an empty list"),
            });
            }
            let listed = r.response.points();
            if let Some(twice) = listed
                .iter()
                .enumerate()
                .find_map(|(k, n)| listed[..k].contains(n).then_some(*n))
            {
                return Err(CampaignError::Invalid {
                path: p.to_string(),
                message: format!("recordings[{i}].response: expected one point per response channel, found \"{twice}\" twice"),
            });
            }
            let channels: Vec<&str> = match &r.response {
                Responses::Each(e) => e
                    .iter()
                    .filter_map(|x| match x {
                        ResponseEntry::Channel { channel, .. } => Some(channel.as_str()),
                        ResponseEntry::Point(_) => None,
                    })
                    .collect(),
                Responses::One(_) => Vec::new(),
            };
            if let Some(twice) = channels.iter().enumerate().find_map(|(k, n)| {
                channels[..k]
                    .iter()
                    .find(|m| m.eq_ignore_ascii_case(n))
                    .copied()
            }) {
                return Err(CampaignError::Invalid {
                    path: p.to_string(),
                    message: format!("recordings[{i}].response: expected each channel once (one point per channel), found channel \"{twice}\" twice"),
                });
            }
            let names = std::iter::once(("hit", r.hit.as_str()))
                .chain(r.response.points().into_iter().map(|n| ("response", n)));
            for (what, name) in names {
                if !self.points.is_empty() && !self.points.contains_key(name) {
                    return Err(CampaignError::Invalid {
                    path: p.to_string(),
                    message: format!("recordings[{i}].{what}: expected one of the [points] ({}), found \"{name}\"", self.points.keys().cloned().collect::<Vec<_>>().join(", ")),
                });
                }
            }
        }
        Ok(())
    }

    /// Reads and checks a campaign file.
    ///
    /// # Errors
    /// [`CampaignError::Io`] when it cannot be read, [`CampaignError::Invalid`] naming the key
    /// that is wrong.
    pub fn from_file(path: &Path) -> Result<CampaignSpec, CampaignError> {
        let p = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| CampaignError::Io {
            path: p.clone(),
            source: e,
        })?;
        let spec: CampaignSpec = toml::from_str(&text).map_err(|e| CampaignError::Invalid {
            path: p.clone(),
            message: e.to_string().trim_end().to_string(),
        })?;
        if spec.recordings.is_empty() {
            return Err(CampaignError::Invalid {
                path: p,
                message: "no [[recordings]]".into(),
            });
        }
        spec.check_recordings(&p)?;
        if let Some(message) = spec.signal.problem() {
            return Err(CampaignError::Invalid { path: p, message });
        }
        if let Some(id) = &spec.identify {
            if id.starts == 0 {
                return Err(CampaignError::Invalid {
                    path: p.clone(),
                    message: "identify.starts: expected at least 1 (the first start is the rotor file's values), found 0".into(),
                });
            }
            if id.free.is_empty() {
                return Err(CampaignError::Invalid {
                    path: p.clone(),
                    message:
                        "identify.free: expected at least one parameter path, found an empty list"
                            .into(),
                });
            }
            for (k, b) in &id.bounds {
                if !id.free.contains(k) {
                    return Err(CampaignError::Invalid {
                        path: p.clone(),
                        message: format!("identify.bounds: `{k}` is not in identify.free"),
                    });
                }
                if !(b[0] > 0.0 && b[1] > b[0]) {
                    return Err(CampaignError::Invalid {
                        path: p.clone(),
                        message: format!(
                            "identify.bounds.{k}: expected 0 < lower < upper, found [{}, {}]",
                            b[0], b[1]
                        ),
                    });
                }
            }
        }
        Ok(spec)
    }
}
