//! A pass of our own over the XML (roxmltree) beside mjcf-rs's: the line of every element the
//! import uses (mjcf-rs keeps none), what mjcf-rs drops (`<option density viscosity wind>`, a
//! geom's `fluidshape` and `fluidcoef`), and the elements refused before mjcf-rs reads anything.
//! Bodies are listed in document order, as mjcf-rs lists them (depth first, parents before
//! children), so that body `i` here is mjcf-rs's body `i + 1` (its 0 is the world).

use crate::error::{ImportError, Place};
use crate::source::XmlFile;
use crate::xml::{self, number, numbers, place};
use glam::DVec3;
use roxmltree::{Document, Node};

/// Elements refused wherever they are: they change what the robot is in ways the import does not
/// follow yet (`docs/import.md`).
const REFUSED: [(&str, &str); 8] = [
    ("include", "inline the included file: includes are not imported yet"),
    ("frame", "write the frame's pose into its bodies and geoms: frames are not imported yet"),
    ("attach", "attached models are not imported yet"),
    ("replicate", "write the copies out: replicate is not imported yet"),
    ("composite", "composite objects are not imported"),
    ("flexcomp", "flexible objects are not imported"),
    ("equality", "equality constraints are not imported yet (they would change the robot's motion)"),
    ("tendon", "tendons are not imported yet (they would change the robot's motion)"),
];

/// What `<option>` says of the water and the step (MuJoCo's defaults: no water, 2 ms, Euler).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct FileWater {
    /// `density`, kg/m^3.
    pub density: f64,
    /// `viscosity`, Pa s.
    pub viscosity: f64,
    /// `wind`, world frame, m/s.
    pub wind: DVec3,
    /// The `<option>` element, if the file has one.
    pub place: Option<Place>,
}

/// A geom's `fluidshape="ellipsoid"` and its `fluidcoef` (blunt, slender, angular, Kutta,
/// Magnus; MuJoCo's defaults 0.5 0.25 1.5 1.0 1.0).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct GeomFluid {
    /// The five coefficients.
    pub coefficients: [f64; 5],
}

/// A geom's place and its fluid attributes.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct GeomPlace {
    /// The element.
    pub place: Place,
    /// `fluidshape="ellipsoid"`, if set.
    pub fluid: Option<GeomFluid>,
}

/// A body's place and its children's, in mjcf-rs's order.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct BodyPlace {
    /// The `<body>` element.
    pub place: Place,
    /// Its `<joint>` and `<freejoint>` children.
    pub joints: Vec<Place>,
    /// Its `<geom>` children.
    pub geoms: Vec<GeomPlace>,
    /// Its `<inertial>`, if any.
    pub inertial: Option<Place>,
}

impl BodyPlace {
    /// The place of the body's `i`-th joint, or the body's own if the file has fewer (mjcf-rs and
    /// this pass read the same children, so it has not).
    pub(crate) fn joint(&self, i: usize) -> &Place {
        self.joints.get(i).unwrap_or(&self.place)
    }
}

/// What the pass found.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Places {
    /// The water and step of `<option>`.
    pub water: FileWater,
    /// `<worldbody>`'s own geoms (a floor): not part of any robot.
    pub world_geoms: Vec<Place>,
    /// Every `<body>`, in document order.
    pub bodies: Vec<BodyPlace>,
    /// Every actuator (each child of `<actuator>`), in document order.
    pub actuators: Vec<Place>,
}

/// The pass over `file`.
pub(crate) fn read(file: &XmlFile) -> Result<Places, ImportError> {
    let doc = xml::parse(file)?;
    let root = doc.root_element();
    let at = |node: Node<'_, '_>| place(file, &doc, node);
    if root.tag_name().name() != "mujoco" {
        return Err(ImportError::at(&at(root), "expected an MJCF file, whose root element is <mujoco>"));
    }
    for node in root.descendants().filter(Node::is_element) {
        let tag = node.tag_name().name();
        if let Some((_, why)) = REFUSED.iter().find(|(refused, _)| *refused == tag) {
            return Err(ImportError::at(&at(node), *why));
        }
        let in_default = node.ancestors().any(|a| a.tag_name().name() == "default");
        if in_default && tag == "geom" {
            for attribute in ["fluidshape", "fluidcoef"] {
                if node.attribute(attribute).is_some() {
                    return Err(ImportError::at(
                        &at(node),
                        format!("`{attribute}` is read on a <geom> itself, not from a default class: move it there"),
                    ));
                }
            }
        }
    }
    let mut water = FileWater { density: 0.0, viscosity: 0.0, wind: DVec3::ZERO, place: None };
    let mut places =
        Places { water: water.clone(), world_geoms: Vec::new(), bodies: Vec::new(), actuators: Vec::new() };
    for child in root.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "option" => {
                let here = at(child);
                water.density = number(child, "density", &here)?.unwrap_or(0.0);
                water.viscosity = number(child, "viscosity", &here)?.unwrap_or(0.0);
                if let Some(wind) = numbers::<3>(child, "wind", &here)? {
                    water.wind = DVec3::from_array(wind);
                }
                water.place = Some(here);
            }
            "worldbody" => {
                for node in child.children().filter(Node::is_element) {
                    match node.tag_name().name() {
                        "geom" => places.world_geoms.push(at(node)),
                        "joint" | "freejoint" => {
                            return Err(ImportError::at(
                                &at(node),
                                "a joint joins a body to its parent: it belongs inside a <body>, not in <worldbody>",
                            ));
                        }
                        "body" => bodies(file, &doc, node, &mut places.bodies)?,
                        _ => {}
                    }
                }
            }
            "actuator" => places.actuators.extend(child.children().filter(Node::is_element).map(at)),
            _ => {}
        }
    }
    places.water = water;
    Ok(places)
}

/// `node` (a `<body>`) and the bodies inside it, depth first.
fn bodies(file: &XmlFile, doc: &Document<'_>, node: Node<'_, '_>, out: &mut Vec<BodyPlace>) -> Result<(), ImportError> {
    let mut body = BodyPlace { place: place(file, doc, node), joints: Vec::new(), geoms: Vec::new(), inertial: None };
    let index = out.len();
    out.push(body.clone());
    for child in node.children().filter(Node::is_element) {
        match child.tag_name().name() {
            "joint" | "freejoint" => body.joints.push(place(file, doc, child)),
            "geom" => {
                let here = place(file, doc, child);
                let fluid = geom_fluid(child, &here)?;
                body.geoms.push(GeomPlace { place: here, fluid });
            }
            "inertial" => body.inertial = Some(place(file, doc, child)),
            "body" => bodies(file, doc, child, out)?,
            _ => {}
        }
    }
    out[index] = body;
    Ok(())
}

/// A geom's `fluidshape` and `fluidcoef`.
fn geom_fluid(node: Node<'_, '_>, here: &Place) -> Result<Option<GeomFluid>, ImportError> {
    let coefficients = numbers::<5>(node, "fluidcoef", here)?;
    match node.attribute("fluidshape") {
        None | Some("none") => {
            if coefficients.is_some() {
                return Err(ImportError::at(here, "`fluidcoef` without `fluidshape=\"ellipsoid\"` has no effect"));
            }
            Ok(None)
        }
        Some("ellipsoid") => Ok(Some(GeomFluid { coefficients: coefficients.unwrap_or([0.5, 0.25, 1.5, 1.0, 1.0]) })),
        Some(other) => {
            Err(ImportError::at(here, format!("expected fluidshape \"none\" or \"ellipsoid\", got \"{other}\"")))
        }
    }
}
