//! Reading a `.rrd` recording back with rerun's own decoder: what was logged where, on which
//! timelines, and the logged poses and scalars, exactly as stored (f32 poses, f64 scalars); and the
//! text of the viewer layout (view names, entity queries, the time panel's timeline).

use re_chunk::Chunk;
use re_chunk::external::arrow::datatypes::DataType;
use re_log_encoding::DecoderApp;
use re_log_types::{LogMsg, StoreKind};
use std::collections::{BTreeMap, BTreeSet};
use std::io::BufReader;
use std::path::{Path, PathBuf};

/// What can go wrong when reading a recording.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The file cannot be opened.
    #[error("cannot open {path}: {source}")]
    Open {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The decoder rejected the data.
    #[error("{path} is not a readable Rerun recording: {message}")]
    Decode {
        /// The file.
        path: PathBuf,
        /// The decoder's message.
        message: String,
    },
}

/// One sample of an entity on the `step` timeline.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct RecordedSample {
    /// The step index.
    pub step: i64,
    /// Simulated time, ns (the `sim_time` timeline).
    pub time_ns: i64,
    /// A pose's translation, if this entity logs poses.
    pub translation: Option<[f32; 3]>,
    /// A pose's quaternion (x, y, z, w), if this entity logs poses.
    pub quaternion: Option<[f32; 4]>,
    /// A scalar, if this entity logs scalars.
    pub scalar: Option<f64>,
    /// A text log entry or text document, if this entity logs text.
    pub text: Option<String>,
}

/// Everything logged at one entity path.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct EntityRecord {
    /// Timelines this entity was logged on.
    pub timelines: BTreeSet<String>,
    /// Components logged statically (e.g. `Boxes3D:half_sizes`).
    pub static_components: BTreeSet<String>,
    /// Components logged on the timelines.
    pub components: BTreeSet<String>,
    /// Samples in step order.
    pub samples: Vec<RecordedSample>,
}

/// A recording's data store, by entity path without the leading `/`, and its layout's text.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Recording {
    /// The entities.
    pub entities: BTreeMap<String, EntityRecord>,
    /// Every text value of the blueprint (the viewer layout), by component: e.g.
    /// `ViewBlueprint:display_name`, `ViewContents:query`, `TimePanelBlueprint:timeline`.
    pub blueprint: BTreeMap<String, Vec<String>>,
}

/// Reads a `.rrd` file.
///
/// # Errors
/// [`ReadError`] when the file cannot be opened or decoded.
pub fn read_recording(path: &Path) -> Result<Recording, ReadError> {
    let decode = |message: String| ReadError::Decode { path: path.to_owned(), message };
    let file = std::fs::File::open(path).map_err(|source| ReadError::Open { path: path.to_owned(), source })?;
    let mut recording = Recording::default();
    for msg in DecoderApp::decode_lazy(BufReader::new(file)) {
        let msg = msg.map_err(|e| decode(e.to_string()))?;
        let LogMsg::ArrowMsg(store, arrow) = msg else { continue };
        let chunk = Chunk::from_arrow_msg(&arrow).map_err(|e| decode(e.to_string()))?;
        match store.kind() {
            StoreKind::Recording => add_chunk(&mut recording, &chunk),
            StoreKind::Blueprint => add_blueprint_texts(&mut recording.blueprint, &chunk),
        }
    }
    for entity in recording.entities.values_mut() {
        entity.samples.sort_by_key(|s| s.step);
    }
    Ok(recording)
}

fn add_blueprint_texts(texts: &mut BTreeMap<String, Vec<String>>, chunk: &Chunk) {
    for descriptor in chunk.component_descriptors() {
        let component = descriptor.component;
        let is_text = chunk
            .components()
            .get_array(component)
            .is_some_and(|list| matches!(list.values().data_type(), DataType::Utf8));
        if is_text {
            let values = chunk.iter_slices::<String>(component).flatten().map(|v| v.to_string());
            texts.entry(component.to_string()).or_default().extend(values);
        }
    }
}

fn add_chunk(recording: &mut Recording, chunk: &Chunk) {
    let path = chunk.entity_path().to_string().trim_start_matches('/').to_owned();
    let entity = recording.entities.entry(path).or_default();
    let names: Vec<String> = chunk.component_descriptors().map(|d| d.component.to_string()).collect();
    if chunk.is_static() {
        entity.static_components.extend(names);
        return;
    }
    entity.components.extend(names);
    entity.timelines.extend(chunk.timelines().keys().map(ToString::to_string));
    let column = |name: &str| chunk.timelines().iter().find(|(k, _)| k.as_str() == name).map(|(_, c)| c.times_raw());
    let steps = column(crate::TIMELINE_STEP).unwrap_or_default();
    let times = column(crate::TIMELINE_TIME).unwrap_or_default();
    let mut samples: Vec<RecordedSample> = (0..chunk.num_rows())
        .map(|row| RecordedSample {
            step: steps.get(row).copied().unwrap_or_default(),
            time_ns: times.get(row).copied().unwrap_or_default(),
            ..RecordedSample::default()
        })
        .collect();
    for descriptor in chunk.component_descriptors() {
        let component = descriptor.component;
        match component.as_str() {
            "Transform3D:translation" => {
                for (sample, values) in samples.iter_mut().zip(chunk.iter_slices::<[f32; 3]>(component)) {
                    sample.translation = values.first().copied();
                }
            }
            "Transform3D:quaternion" => {
                for (sample, values) in samples.iter_mut().zip(chunk.iter_slices::<[f32; 4]>(component)) {
                    sample.quaternion = values.first().copied();
                }
            }
            "Scalars:scalars" => {
                for (sample, values) in samples.iter_mut().zip(chunk.iter_slices::<f64>(component)) {
                    sample.scalar = values.first().copied();
                }
            }
            "TextLog:text" | "TextDocument:text" => {
                for (sample, values) in samples.iter_mut().zip(chunk.iter_slices::<String>(component)) {
                    sample.text = values.first().map(ToString::to_string);
                }
            }
            _ => {}
        }
    }
    entity.samples.extend(samples);
}
