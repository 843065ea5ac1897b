//! SSP system structure descriptions (.ssd, .ssp, .ssv).
//!
//! [`SystemStructure::open`] reads an `.ssp` archive (extracted with
//! [`archive::extract`]) or a bare `.ssd` file into plain data:
//! components with their connectors and parameter values, connections with optional linear
//! transformations, unit definitions, the default experiment and exosim's own master settings
//! (an annotation of type [`MASTER_ANNOTATION`]). Nothing is loaded from the FMUs here.
//!
//! Elements and attributes are matched by local name, so the `ssd:`/`ssc:`/`ssv:` prefixes (or
//! none) may be anything. Every error names the file, the line and the element, and the attribute
//! and value where one is at fault.

use std::fmt;
use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::import::archive::{self, ArchiveError};

/// The `type` of the `ssc:Annotation` that carries exosim's master settings.
pub const MASTER_ANNOTATION: &str = "org.exosim.master";

/// The root entry of an `.ssp` archive.
pub const SSD_ENTRY: &str = "SystemStructure.ssd";

/// A system: components, how they are connected, and how to co-simulate them.
#[derive(Clone, Debug, PartialEq)]
pub struct SystemStructure {
    /// `name` of the `SystemStructureDescription`.
    pub name: String,
    /// The components of the (single, top-level) system, in document order.
    pub components: Vec<ComponentDecl>,
    /// The connections, in document order.
    pub connections: Vec<ConnectionDecl>,
    /// Unit definitions (`ssc:Units`).
    pub units: Vec<UnitDecl>,
    /// `DefaultExperiment`, if present.
    pub default_experiment: Option<DefaultExperimentDecl>,
    /// exosim's master settings (all unset when the annotation is absent).
    pub master: MasterSettings,
    /// Folder that component `source`s and parameter-binding `source`s are relative to.
    pub base_dir: PathBuf,
    /// The `.ssd` file that was read (for messages).
    pub file: PathBuf,
}

/// One `ssd:Component`.
#[derive(Clone, Debug, PartialEq)]
pub struct ComponentDecl {
    /// Instance name, unique in the system.
    pub name: String,
    /// `source` attribute: the FMU, relative to [`SystemStructure::base_dir`] (e.g.
    /// `resources/Pid.fmu`).
    pub source: String,
    /// Declared connectors, in document order.
    pub connectors: Vec<ConnectorDecl>,
    /// Parameter values from all parameter bindings, later bindings overriding earlier ones.
    pub parameters: Vec<ParameterDecl>,
}

/// One `ssd:Connector` of a component.
#[derive(Clone, Debug, PartialEq)]
pub struct ConnectorDecl {
    /// Connector name (the FMU variable name).
    pub name: String,
    /// `kind` attribute.
    pub kind: ConnectorKind,
    /// The type element (`ssc:Real`, ...).
    pub value_type: ConnectorType,
}

/// `kind` of a connector.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ConnectorKind {
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `parameter`.
    Parameter,
    /// `calculatedParameter`.
    CalculatedParameter,
    /// `inout`.
    Inout,
}

/// Type of a connector.
#[derive(Clone, Debug, PartialEq)]
pub enum ConnectorType {
    /// `ssc:Real`, with its optional `unit` (a name from [`SystemStructure::units`]).
    Real {
        /// `unit` attribute.
        unit: Option<String>,
    },
    /// `ssc:Integer`.
    Integer,
    /// `ssc:Boolean`.
    Boolean,
    /// `ssc:String`.
    String,
    /// `ssc:Enumeration`.
    Enumeration,
}

/// One parameter value bound to a component.
#[derive(Clone, Debug, PartialEq)]
pub struct ParameterDecl {
    /// Parameter (connector / FMU variable) name, with the binding's `prefix` prepended.
    pub name: String,
    /// The value.
    pub value: ParameterValue,
    /// `unit` of an `ssv:Real` value.
    pub unit: Option<String>,
}

/// Value of a parameter.
#[derive(Clone, Debug, PartialEq)]
pub enum ParameterValue {
    /// `ssv:Real value`, in [`ParameterDecl::unit`] if given.
    Real(f64),
    /// `ssv:Integer value`.
    Integer(i64),
    /// `ssv:Boolean value`.
    Boolean(bool),
    /// `ssv:String value`.
    String(String),
    /// `ssv:Enumeration value` (the item name).
    Enumeration(String),
}

/// One `ssd:Connection`: `start` feeds `end`.
#[derive(Clone, Debug, PartialEq)]
pub struct ConnectionDecl {
    /// Component of the start connector; `None` for a connector of the system itself.
    pub start_element: Option<String>,
    /// Name of the start connector.
    pub start_connector: String,
    /// Component of the end connector; `None` for a connector of the system itself.
    pub end_element: Option<String>,
    /// Name of the end connector.
    pub end_connector: String,
    /// `ssc:LinearTransformation`: end = factor * start + offset.
    pub transformation: Option<LinearTransformation>,
}

/// `ssc:LinearTransformation` of a connection: end = `factor` * start + `offset`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LinearTransformation {
    /// Multiplier (dimensionless), default 1.
    pub factor: f64,
    /// Added after scaling, in the end connector's unit; default 0.
    pub offset: f64,
}

/// One `ssc:Unit`.
#[derive(Clone, Debug, PartialEq)]
pub struct UnitDecl {
    /// Unit name as used by `unit` attributes.
    pub name: String,
    /// Its definition in SI base units.
    pub base: BaseUnit,
}

/// `ssc:BaseUnit`: value in SI = `factor` * value + `offset`, with the SI unit
/// kg^kg m^m s^s A^A K^K mol^mol cd^cd rad^rad.
#[derive(Clone, Copy, Debug, PartialEq)]
#[allow(non_snake_case)]
pub struct BaseUnit {
    /// Exponent of the kilogram.
    pub kg: i32,
    /// Exponent of the metre.
    pub m: i32,
    /// Exponent of the second.
    pub s: i32,
    /// Exponent of the ampere.
    pub A: i32,
    /// Exponent of the kelvin.
    pub K: i32,
    /// Exponent of the mole.
    pub mol: i32,
    /// Exponent of the candela.
    pub cd: i32,
    /// Exponent of the radian.
    pub rad: i32,
    /// Scale to SI, default 1.
    pub factor: f64,
    /// Offset to SI (in SI units), default 0.
    pub offset: f64,
}

impl Default for BaseUnit {
    fn default() -> Self {
        Self {
            kg: 0,
            m: 0,
            s: 0,
            A: 0,
            K: 0,
            mol: 0,
            cd: 0,
            rad: 0,
            factor: 1.0,
            offset: 0.0,
        }
    }
}

/// `ssd:DefaultExperiment`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct DefaultExperimentDecl {
    /// `startTime`, in s.
    pub start_time: Option<f64>,
    /// `stopTime`, in s.
    pub stop_time: Option<f64>,
}

/// exosim's master settings, from the `Master` element of an annotation of type
/// [`MASTER_ANNOTATION`] on the system or the root. Unset fields take the master's defaults.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MasterSettings {
    /// `algorithm`, e.g. `gauss-seidel` or `jacobi` (checked by the master, not here).
    pub algorithm: Option<String>,
    /// `stepSize`: the (initial) communication step, in s; > 0.
    pub step_size: Option<f64>,
    /// `tolerance`: relative tolerance of error-controlled stepping and iterations; > 0.
    pub tolerance: Option<f64>,
    /// `maxIterations`: per step, for iterative algorithms.
    pub max_iterations: Option<u32>,
    /// `minStep`: smallest communication step, in s; > 0.
    pub min_step: Option<f64>,
    /// `maxStep`: largest communication step, in s; > 0.
    pub max_step: Option<f64>,
    /// `coupling` of the iterative algorithm: `hold` (the theta-weighted held value) or
    /// `hermite` (cubic Hermite inputs where the FMUs allow them); `Some(true)` for `hermite`.
    pub hermite_coupling: Option<bool>,
    /// `order`: component names (whitespace separated in the file) in stepping order.
    pub order: Vec<String>,
    /// `Rate component factor` children: the component takes `factor` (>= 1) sub-steps per
    /// communication step.
    pub rates: Vec<(String, u32)>,
}

/// Why a system structure could not be read. The `Display` names the file, the line, the
/// element and the attribute and value at fault.
#[derive(Debug)]
pub enum SspError {
    /// A file could not be read or written.
    Io {
        /// The file.
        file: PathBuf,
        /// The I/O error.
        source: io::Error,
    },
    /// The `.ssp` archive could not be extracted or written.
    Archive(ArchiveError),
    /// The XML is not well formed.
    Xml {
        /// The file.
        file: PathBuf,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column (in characters) of the error.
        column: usize,
        /// What the parser reported.
        message: String,
    },
    /// A required attribute is absent.
    MissingAttribute {
        /// The file.
        file: PathBuf,
        /// 1-based line of the element.
        line: usize,
        /// The element (local name, with its `name` if it has one).
        element: String,
        /// The attribute.
        attribute: &'static str,
    },
    /// An attribute value that cannot be used.
    BadValue {
        /// The file.
        file: PathBuf,
        /// 1-based line of the element.
        line: usize,
        /// The element (local name, with its `name` if it has one).
        element: String,
        /// The attribute.
        attribute: String,
        /// The value found.
        value: String,
        /// What was expected instead.
        expected: Box<str>,
    },
    /// A structural problem: a missing or unexpected element, an unsupported feature, a duplicate
    /// or unknown name.
    Invalid {
        /// The file.
        file: PathBuf,
        /// 1-based line of the element.
        line: usize,
        /// The element (local name, with its `name` if it has one).
        element: String,
        /// What is wrong.
        message: String,
    },
}

impl fmt::Display for SspError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io { file, source } => write!(f, "{}: {source}", file.display()),
            Self::Archive(e) => write!(f, "{e}"),
            Self::Xml {
                file,
                line,
                column,
                message,
            } => write!(
                f,
                "{}:{line}:{column}: malformed XML: {message}",
                file.display()
            ),
            Self::MissingAttribute {
                file,
                line,
                element,
                attribute,
            } => write!(
                f,
                "{}:{line}: {element}: missing required attribute `{attribute}`",
                file.display()
            ),
            Self::BadValue {
                file,
                line,
                element,
                attribute,
                value,
                expected,
            } => write!(
                f,
                "{}:{line}: {element}: attribute `{attribute}` = {value:?}: expected {expected}",
                file.display()
            ),
            Self::Invalid {
                file,
                line,
                element,
                message,
            } => write!(f, "{}:{line}: {element}: {message}", file.display()),
        }
    }
}

impl std::error::Error for SspError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            Self::Io { source, .. } => Some(source),
            Self::Archive(e) => Some(e),
            _ => None,
        }
    }
}

impl From<ArchiveError> for SspError {
    fn from(e: ArchiveError) -> Self {
        Self::Archive(e)
    }
}

// ---------------------------------------------------------------------------------------------
// A small element tree: local names, attributes, children and the byte offset of each element.

#[derive(Debug)]
struct Node {
    /// Local name (prefix stripped).
    name: String,
    /// (local name, unescaped value); namespace declarations left out.
    attrs: Vec<(String, String)>,
    children: Vec<Node>,
    /// Byte offset of the `<` in the text.
    offset: usize,
}

impl Node {
    fn attr(&self, name: &str) -> Option<&str> {
        self.attrs
            .iter()
            .find(|(k, _)| k == name)
            .map(|(_, v)| v.as_str())
    }

    fn children_named<'a>(&'a self, name: &'a str) -> impl Iterator<Item = &'a Node> + 'a {
        self.children.iter().filter(move |c| c.name == name)
    }

    fn child(&self, name: &str) -> Option<&Node> {
        self.children.iter().find(|c| c.name == name)
    }

    /// `Component "pid"` or `Units`: how messages name the element.
    fn label(&self) -> String {
        match self.attr("name") {
            Some(n) => format!("<{} name={n:?}>", self.name),
            None => format!("<{}>", self.name),
        }
    }
}

/// 1-based line and column (in characters) of a byte offset.
fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.bytes().filter(|&b| b == b'\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, before[line_start..].chars().count() + 1)
}

fn local(name: &[u8]) -> String {
    String::from_utf8_lossy(name).into_owned()
}

/// Offset of an attribute error from the character after the tag's `<`, and its message
/// without quick-xml's own "position N: " (the caller reports line and column instead).
fn attr_error(err: &quick_xml::events::attributes::AttrError) -> (usize, String) {
    use quick_xml::events::attributes::AttrError;
    let at = match err {
        AttrError::ExpectedEq(p)
        | AttrError::ExpectedValue(p)
        | AttrError::UnquotedValue(p)
        | AttrError::ExpectedQuote(p, _)
        | AttrError::Duplicated(p, _) => *p,
    };
    let text = err.to_string();
    let message = match (err, text.split_once(": ")) {
        (AttrError::Duplicated(..), _) => "duplicated attribute".to_string(),
        (_, Some((head, tail))) if head.starts_with("position ") => tail.to_string(),
        _ => text,
    };
    (at, message)
}

/// Parses `text` into a tree, returning the root element.
fn parse_tree(text: &str, file: &Path) -> Result<Node, SspError> {
    let xml_error = |offset: u64, message: String| {
        let (line, column) = line_column(text, usize::try_from(offset).unwrap_or(usize::MAX));
        SspError::Xml {
            file: file.to_path_buf(),
            line,
            column,
            message,
        }
    };
    let mut reader = Reader::from_str(text);
    reader.config_mut().check_end_names = true;
    let mut stack: Vec<Node> = Vec::new();
    let mut root: Option<Node> = None;
    loop {
        let before = reader.buffer_position();
        let event = reader
            .read_event()
            .map_err(|e| xml_error(reader.error_position(), e.to_string()))?;
        let start_node = |e: &BytesStart| -> Result<Node, SspError> {
            let mut attrs = Vec::new();
            for attr in e.attributes() {
                let attr = attr.map_err(|err| {
                    let (at, message) = attr_error(&err);
                    xml_error(before + 1 + at as u64, message)
                })?;
                let key = attr.key;
                if key.as_ref() == b"xmlns" || key.as_ref().starts_with(b"xmlns:") {
                    continue;
                }
                let value = attr
                    .unescape_value()
                    .map_err(|err| xml_error(before, err.to_string()))?;
                attrs.push((local(key.local_name().as_ref()), value.into_owned()));
            }
            Ok(Node {
                name: local(e.local_name().as_ref()),
                attrs,
                children: Vec::new(),
                offset: usize::try_from(before).unwrap_or(usize::MAX),
            })
        };
        match event {
            Event::Start(e) => {
                let node = start_node(&e)?;
                if stack.is_empty() && root.is_some() {
                    return Err(xml_error(before, "more than one root element".into()));
                }
                stack.push(node);
            }
            Event::Empty(e) => {
                let node = start_node(&e)?;
                match stack.last_mut() {
                    Some(parent) => parent.children.push(node),
                    None if root.is_none() => root = Some(node),
                    None => return Err(xml_error(before, "more than one root element".into())),
                }
            }
            Event::End(_) => {
                // check_end_names guarantees a matching open element.
                if let Some(node) = stack.pop() {
                    match stack.last_mut() {
                        Some(parent) => parent.children.push(node),
                        None => root = Some(node),
                    }
                }
            }
            Event::Text(t) if stack.is_empty() && !t.iter().all(u8::is_ascii_whitespace) => {
                return Err(xml_error(before, "text outside the root element".into()));
            }
            Event::Eof => break,
            _ => {}
        }
    }
    if let Some(open) = stack.last() {
        let (line, _) = line_column(text, open.offset);
        return Err(xml_error(
            text.len() as u64,
            format!(
                "unexpected end of file: element <{}> opened on line {line} is not closed",
                open.name
            ),
        ));
    }
    root.ok_or_else(|| xml_error(0, "no root element".into()))
}

// ---------------------------------------------------------------------------------------------
// Interpreting the tree.

/// One parsed XML file: its path and text, for messages.
struct Doc<'a> {
    file: &'a Path,
    text: &'a str,
}

impl Doc<'_> {
    fn line(&self, node: &Node) -> usize {
        line_column(self.text, node.offset).0
    }

    fn invalid(&self, node: &Node, message: impl Into<String>) -> SspError {
        SspError::Invalid {
            file: self.file.to_path_buf(),
            line: self.line(node),
            element: node.label(),
            message: message.into(),
        }
    }

    fn bad_value(&self, node: &Node, attribute: &str, value: &str, expected: &str) -> SspError {
        SspError::BadValue {
            file: self.file.to_path_buf(),
            line: self.line(node),
            element: node.label(),
            attribute: attribute.to_string(),
            value: value.to_string(),
            expected: expected.into(),
        }
    }

    fn required<'n>(&self, node: &'n Node, attribute: &'static str) -> Result<&'n str, SspError> {
        node.attr(attribute)
            .ok_or_else(|| SspError::MissingAttribute {
                file: self.file.to_path_buf(),
                line: self.line(node),
                element: node.label(),
                attribute,
            })
    }

    /// A required, non-empty name attribute.
    fn required_name(&self, node: &Node, attribute: &'static str) -> Result<String, SspError> {
        let value = self.required(node, attribute)?;
        if value.trim().is_empty() {
            return Err(self.bad_value(node, attribute, value, "a non-empty name"));
        }
        Ok(value.to_string())
    }

    fn opt_f64(&self, node: &Node, attribute: &str) -> Result<Option<f64>, SspError> {
        node.attr(attribute)
            .map(|v| {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| self.bad_value(node, attribute, v, "a number"))
            })
            .transpose()
    }

    fn opt_finite(&self, node: &Node, attribute: &str) -> Result<Option<f64>, SspError> {
        match self.opt_f64(node, attribute)? {
            Some(x) if !x.is_finite() => Err(self.bad_value(
                node,
                attribute,
                node.attr(attribute).unwrap_or_default(),
                "a finite number",
            )),
            other => Ok(other),
        }
    }

    fn opt_positive(&self, node: &Node, attribute: &str) -> Result<Option<f64>, SspError> {
        match self.opt_f64(node, attribute)? {
            Some(x) if !(x.is_finite() && x > 0.0) => Err(self.bad_value(
                node,
                attribute,
                node.attr(attribute).unwrap_or_default(),
                "a finite number > 0",
            )),
            other => Ok(other),
        }
    }

    fn opt_i32(&self, node: &Node, attribute: &str) -> Result<i32, SspError> {
        node.attr(attribute).map_or(Ok(0), |v| {
            v.trim()
                .parse::<i32>()
                .map_err(|_| self.bad_value(node, attribute, v, "an integer exponent"))
        })
    }

    fn opt_u32(&self, node: &Node, attribute: &str) -> Result<Option<u32>, SspError> {
        node.attr(attribute)
            .map(|v| {
                v.trim()
                    .parse::<u32>()
                    .map_err(|_| self.bad_value(node, attribute, v, "a non-negative integer"))
            })
            .transpose()
    }
}

/// Parses an `xs:boolean`.
fn parse_bool(value: &str) -> Option<bool> {
    match value.trim() {
        "true" | "1" => Some(true),
        "false" | "0" => Some(false),
        _ => None,
    }
}

/// The master settings found so far, with the line they came from (to report duplicates).
struct MasterFound {
    settings: MasterSettings,
    line: usize,
}

impl SystemStructure {
    /// Reads a `.ssp` (a zip, recognised by its extension or content: extracted to `work_dir`
    /// with [`archive::extract`], then `SystemStructure.ssd` is read from there and `base_dir` is
    /// `work_dir`) or a `.ssd` file (`base_dir` = its folder).
    pub fn open(path: &Path, work_dir: &Path) -> Result<Self, SspError> {
        let io_error = |source| SspError::Io {
            file: path.to_path_buf(),
            source,
        };
        let is_ssp_name = path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("ssp"));
        let bytes = fs::read(path).map_err(io_error)?;
        let is_zip = bytes.starts_with(b"PK\x03\x04") || bytes.starts_with(b"PK\x05\x06");
        if is_ssp_name || is_zip {
            drop(bytes);
            archive::extract(path, work_dir)?;
            let ssd = work_dir.join(SSD_ENTRY);
            let bytes = fs::read(&ssd).map_err(|source| SspError::Io {
                file: ssd.clone(),
                source,
            })?;
            let text = decode(&bytes, &ssd)?;
            return Self::parse(text, &ssd, work_dir);
        }
        let text = decode(&bytes, path)?;
        let base_dir = match path.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        Self::parse(text, path, &base_dir)
    }

    /// Parses SSD text. `file` is used in messages and stored in [`SystemStructure::file`];
    /// `base_dir` is where component and parameter-binding `source`s are relative to (parameter
    /// binding `.ssv` files are read from there).
    pub fn parse(text: &str, file: &Path, base_dir: &Path) -> Result<Self, SspError> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let root = parse_tree(text, file)?;
        let doc = Doc { file, text };
        if root.name != "SystemStructureDescription" {
            return Err(doc.invalid(&root, "root element must be SystemStructureDescription"));
        }
        let name = doc.required_name(&root, "name")?;
        let mut master: Option<MasterFound> = None;
        let mut system: Option<&Node> = None;
        let mut units = Vec::new();
        let mut default_experiment = None;
        for child in &root.children {
            match child.name.as_str() {
                "System" => {
                    if system.is_some() {
                        return Err(doc.invalid(child, "more than one System in the description"));
                    }
                    system = Some(child);
                }
                "Units" => units = parse_units(&doc, child)?,
                "DefaultExperiment" => {
                    default_experiment = Some(DefaultExperimentDecl {
                        start_time: doc.opt_finite(child, "startTime")?,
                        stop_time: doc.opt_finite(child, "stopTime")?,
                    });
                    if let Some(a) = child.child("Annotations") {
                        find_master(&doc, a, &mut master)?;
                    }
                }
                "Annotations" => find_master(&doc, child, &mut master)?,
                _ => {}
            }
        }
        if let Some(DefaultExperimentDecl {
            start_time: Some(start),
            stop_time: Some(stop),
        }) = default_experiment
        {
            if stop < start {
                let node = root.child("DefaultExperiment").unwrap_or(&root);
                return Err(doc.bad_value(
                    node,
                    "stopTime",
                    node.attr("stopTime").unwrap_or_default(),
                    &format!("a time >= startTime ({start})"),
                ));
            }
        }
        let system =
            system.ok_or_else(|| doc.invalid(&root, "no System element in the description"))?;
        let (components, connections) = parse_system(&doc, system, base_dir, &mut master)?;
        if let Some(found) = &master {
            check_master_names(&doc, found, &components)?;
        }
        Ok(Self {
            name,
            components,
            connections,
            units,
            default_experiment,
            master: master.map(|m| m.settings).unwrap_or_default(),
            base_dir: base_dir.to_path_buf(),
            file: file.to_path_buf(),
        })
    }

    /// The component called `name`.
    pub fn component(&self, name: &str) -> Option<&ComponentDecl> {
        self.components.iter().find(|c| c.name == name)
    }

    /// The unit called `name`.
    pub fn unit(&self, name: &str) -> Option<&UnitDecl> {
        self.units.iter().find(|u| u.name == name)
    }
}

fn decode<'a>(bytes: &'a [u8], file: &Path) -> Result<&'a str, SspError> {
    std::str::from_utf8(bytes).map_err(|e| SspError::Io {
        file: file.to_path_buf(),
        source: io::Error::new(io::ErrorKind::InvalidData, format!("not UTF-8: {e}")),
    })
}

fn parse_units(doc: &Doc, units: &Node) -> Result<Vec<UnitDecl>, SspError> {
    let mut out: Vec<UnitDecl> = Vec::new();
    for unit in units.children_named("Unit") {
        let name = doc.required_name(unit, "name")?;
        if out.iter().any(|u| u.name == name) {
            return Err(doc.invalid(unit, "duplicate unit name"));
        }
        let b = unit
            .child("BaseUnit")
            .ok_or_else(|| doc.invalid(unit, "no BaseUnit element"))?;
        let base = BaseUnit {
            kg: doc.opt_i32(b, "kg")?,
            m: doc.opt_i32(b, "m")?,
            s: doc.opt_i32(b, "s")?,
            A: doc.opt_i32(b, "A")?,
            K: doc.opt_i32(b, "K")?,
            mol: doc.opt_i32(b, "mol")?,
            cd: doc.opt_i32(b, "cd")?,
            rad: doc.opt_i32(b, "rad")?,
            factor: doc.opt_finite(b, "factor")?.unwrap_or(1.0),
            offset: doc.opt_finite(b, "offset")?.unwrap_or(0.0),
        };
        if base.factor == 0.0 {
            return Err(doc.bad_value(
                b,
                "factor",
                b.attr("factor").unwrap_or_default(),
                "a non-zero number",
            ));
        }
        out.push(UnitDecl { name, base });
    }
    Ok(out)
}

/// Looks for our master annotation among the `Annotation`s of an `Annotations` element.
fn find_master(
    doc: &Doc,
    annotations: &Node,
    found: &mut Option<MasterFound>,
) -> Result<(), SspError> {
    for annotation in annotations.children_named("Annotation") {
        if annotation.attr("type") != Some(MASTER_ANNOTATION) {
            continue;
        }
        let master = annotation.child("Master").ok_or_else(|| {
            doc.invalid(
                annotation,
                format!("annotation {MASTER_ANNOTATION:?} has no Master element"),
            )
        })?;
        if let Some(previous) = found {
            return Err(doc.invalid(
                master,
                format!(
                    "second master annotation (the first is on line {})",
                    previous.line
                ),
            ));
        }
        *found = Some(MasterFound {
            settings: parse_master(doc, master)?,
            line: doc.line(master),
        });
    }
    Ok(())
}

fn parse_master(doc: &Doc, master: &Node) -> Result<MasterSettings, SspError> {
    const KNOWN: [&str; 8] = [
        "algorithm",
        "stepSize",
        "tolerance",
        "maxIterations",
        "minStep",
        "maxStep",
        "coupling",
        "order",
    ];
    if let Some((key, value)) = master
        .attrs
        .iter()
        .find(|(k, _)| !KNOWN.contains(&k.as_str()))
    {
        return Err(doc.bad_value(
            master,
            key,
            value,
            &format!("no such attribute; known: {}", KNOWN.join(", ")),
        ));
    }
    let algorithm = match master.attr("algorithm") {
        Some(a) if a.trim().is_empty() => {
            return Err(doc.bad_value(master, "algorithm", a, "an algorithm name"))
        }
        a => a.map(|a| a.trim().to_string()),
    };
    let hermite_coupling = match master.attr("coupling").map(str::trim) {
        None => None,
        Some("hermite") => Some(true),
        Some("hold") => Some(false),
        Some(other) => return Err(doc.bad_value(master, "coupling", other, "hold or hermite")),
    };
    let settings = MasterSettings {
        hermite_coupling,
        algorithm,
        step_size: doc.opt_positive(master, "stepSize")?,
        tolerance: doc.opt_positive(master, "tolerance")?,
        max_iterations: doc.opt_u32(master, "maxIterations")?,
        min_step: doc.opt_positive(master, "minStep")?,
        max_step: doc.opt_positive(master, "maxStep")?,
        order: master
            .attr("order")
            .map(|o| o.split_whitespace().map(str::to_string).collect())
            .unwrap_or_default(),
        rates: master
            .children_named("Rate")
            .map(|rate| {
                let component = doc.required_name(rate, "component")?;
                let factor = doc.required(rate, "factor")?;
                match factor.trim().parse::<u32>() {
                    Ok(f) if f >= 1 => Ok((component, f)),
                    _ => Err(doc.bad_value(rate, "factor", factor, "an integer >= 1")),
                }
            })
            .collect::<Result<_, _>>()?,
    };
    if let (Some(min), Some(max)) = (settings.min_step, settings.max_step) {
        if min > max {
            return Err(doc.bad_value(
                master,
                "minStep",
                master.attr("minStep").unwrap_or_default(),
                &format!("a step <= maxStep ({max})"),
            ));
        }
    }
    Ok(settings)
}

/// The components named by `order` and `Rate` must exist.
fn check_master_names(
    doc: &Doc,
    found: &MasterFound,
    components: &[ComponentDecl],
) -> Result<(), SspError> {
    let settings = &found.settings;
    let names = settings
        .order
        .iter()
        .map(|n| ("order", n))
        .chain(settings.rates.iter().map(|(n, _)| ("Rate component", n)));
    for (attribute, name) in names {
        if !components.iter().any(|c| &c.name == name) {
            return Err(SspError::BadValue {
                file: doc.file.to_path_buf(),
                line: found.line,
                element: "<Master>".into(),
                attribute: attribute.into(),
                value: name.clone(),
                expected: "the name of a component of the system".into(),
            });
        }
    }
    Ok(())
}

fn parse_system(
    doc: &Doc,
    system: &Node,
    base_dir: &Path,
    master: &mut Option<MasterFound>,
) -> Result<(Vec<ComponentDecl>, Vec<ConnectionDecl>), SspError> {
    let mut components: Vec<ComponentDecl> = Vec::new();
    let mut system_connectors: Vec<String> = Vec::new();
    for child in &system.children {
        match child.name.as_str() {
            "Connectors" => {
                for c in child.children_named("Connector") {
                    system_connectors.push(doc.required_name(c, "name")?);
                }
            }
            "Elements" => {
                for element in &child.children {
                    match element.name.as_str() {
                        "Component" => {
                            let component = parse_component(doc, element, base_dir)?;
                            if components.iter().any(|c| c.name == component.name) {
                                return Err(doc.invalid(element, "duplicate component name"));
                            }
                            components.push(component);
                        }
                        "System" => {
                            return Err(doc.invalid(element, "nested systems are not supported"))
                        }
                        "SignalDictionaryReference" => {
                            return Err(
                                doc.invalid(element, "signal dictionaries are not supported")
                            )
                        }
                        _ => {}
                    }
                }
            }
            "ParameterBindings" if child.children_named("ParameterBinding").next().is_some() => {
                return Err(doc.invalid(
                    child,
                    "parameter bindings on the system are not supported: bind them on the components",
                ));
            }
            "Annotations" => find_master(doc, child, master)?,
            _ => {}
        }
    }
    let mut connections = Vec::new();
    for list in system.children_named("Connections") {
        for c in list.children_named("Connection") {
            connections.push(parse_connection(doc, c, &components, &system_connectors)?);
        }
    }
    Ok((components, connections))
}

fn parse_connection(
    doc: &Doc,
    c: &Node,
    components: &[ComponentDecl],
    system_connectors: &[String],
) -> Result<ConnectionDecl, SspError> {
    let start_element = c.attr("startElement").map(str::to_string);
    let start_connector = doc.required_name(c, "startConnector")?;
    let end_element = c.attr("endElement").map(str::to_string);
    let end_connector = doc.required_name(c, "endConnector")?;
    let check = |element_attr: &str,
                 element: &Option<String>,
                 connector_attr: &str,
                 connector: &str|
     -> Result<(), SspError> {
        match element {
            Some(e) => {
                let component = components.iter().find(|x| &x.name == e).ok_or_else(|| {
                    doc.bad_value(c, element_attr, e, "the name of a component of the system")
                })?;
                if !component.connectors.iter().any(|x| x.name == connector) {
                    return Err(doc.bad_value(
                        c,
                        connector_attr,
                        connector,
                        &format!("a connector declared by component {e:?}"),
                    ));
                }
            }
            None => {
                if !system_connectors.iter().any(|x| x == connector) {
                    return Err(doc.bad_value(
                        c,
                        connector_attr,
                        connector,
                        &format!("a connector of the system (no {element_attr} given)"),
                    ));
                }
            }
        }
        Ok(())
    };
    check(
        "startElement",
        &start_element,
        "startConnector",
        &start_connector,
    )?;
    check("endElement", &end_element, "endConnector", &end_connector)?;
    let mut transformation = None;
    for t in &c.children {
        match t.name.as_str() {
            "LinearTransformation" => {
                transformation = Some(LinearTransformation {
                    factor: doc.opt_finite(t, "factor")?.unwrap_or(1.0),
                    offset: doc.opt_finite(t, "offset")?.unwrap_or(0.0),
                });
            }
            "BooleanMappingTransformation"
            | "IntegerMappingTransformation"
            | "EnumerationMappingTransformation" => {
                return Err(doc.invalid(t, "only LinearTransformation is supported on connections"))
            }
            _ => {}
        }
    }
    Ok(ConnectionDecl {
        start_element,
        start_connector,
        end_element,
        end_connector,
        transformation,
    })
}

fn parse_component(doc: &Doc, node: &Node, base_dir: &Path) -> Result<ComponentDecl, SspError> {
    let name = doc.required_name(node, "name")?;
    let source = doc.required_name(node, "source")?;
    let mut connectors: Vec<ConnectorDecl> = Vec::new();
    let mut parameters: Vec<ParameterDecl> = Vec::new();
    for list in node.children_named("Connectors") {
        for c in list.children_named("Connector") {
            let connector = parse_connector(doc, c)?;
            if connectors.iter().any(|x| x.name == connector.name) {
                return Err(doc.invalid(c, "duplicate connector name in the component"));
            }
            connectors.push(connector);
        }
    }
    for list in node.children_named("ParameterBindings") {
        for binding in list.children_named("ParameterBinding") {
            for p in parse_binding(doc, binding, base_dir)? {
                match parameters.iter_mut().find(|q| q.name == p.name) {
                    Some(existing) => *existing = p,
                    None => parameters.push(p),
                }
            }
        }
    }
    Ok(ComponentDecl {
        name,
        source,
        connectors,
        parameters,
    })
}

fn parse_connector(doc: &Doc, c: &Node) -> Result<ConnectorDecl, SspError> {
    let name = doc.required_name(c, "name")?;
    let kind_text = doc.required(c, "kind")?;
    let kind = match kind_text {
        "input" => ConnectorKind::Input,
        "output" => ConnectorKind::Output,
        "parameter" => ConnectorKind::Parameter,
        "calculatedParameter" => ConnectorKind::CalculatedParameter,
        "inout" => ConnectorKind::Inout,
        other => {
            return Err(doc.bad_value(
                c,
                "kind",
                other,
                "input, output, parameter, calculatedParameter or inout",
            ))
        }
    };
    let mut value_type = None;
    for t in &c.children {
        let ty = match t.name.as_str() {
            "Real" => ConnectorType::Real {
                unit: t.attr("unit").map(str::to_string),
            },
            "Integer" => ConnectorType::Integer,
            "Boolean" => ConnectorType::Boolean,
            "String" => ConnectorType::String,
            "Enumeration" => ConnectorType::Enumeration,
            "Binary" => return Err(doc.invalid(t, "Binary connectors are not supported")),
            _ => continue,
        };
        if value_type.is_some() {
            return Err(doc.invalid(c, "more than one type element in the connector"));
        }
        value_type = Some(ty);
    }
    let value_type = value_type.ok_or_else(|| {
        doc.invalid(
            c,
            "no type element (ssc:Real, ssc:Integer, ssc:Boolean, ssc:String or ssc:Enumeration)",
        )
    })?;
    Ok(ConnectorDecl {
        name,
        kind,
        value_type,
    })
}

/// The parameters of one `ParameterBinding`, prefixed, in document order.
fn parse_binding(
    doc: &Doc,
    binding: &Node,
    base_dir: &Path,
) -> Result<Vec<ParameterDecl>, SspError> {
    if let Some(mapping) = binding.child("ParameterMapping") {
        return Err(doc.invalid(mapping, "parameter mappings are not supported"));
    }
    let prefix = binding.attr("prefix").unwrap_or("");
    let mut parameters = match (binding.attr("source"), binding.child("ParameterValues")) {
        (Some(_), Some(_)) => {
            return Err(doc.invalid(
                binding,
                "both a `source` and inline ParameterValues: give one of them",
            ))
        }
        (Some(source), None) => {
            if source.trim().is_empty() {
                return Err(doc.bad_value(binding, "source", source, "a path to a .ssv file"));
            }
            let path = base_dir.join(source.strip_prefix("file:").unwrap_or(source));
            let bytes = fs::read(&path).map_err(|e| {
                doc.bad_value(
                    binding,
                    "source",
                    source,
                    &format!("a readable .ssv file (reading {}: {e})", path.display()),
                )
            })?;
            let text = decode(&bytes, &path)?;
            let text = text.strip_prefix('\u{feff}').unwrap_or(text);
            let root = parse_tree(text, &path)?;
            let ssv = Doc { file: &path, text };
            if root.name != "ParameterSet" {
                return Err(ssv.invalid(&root, "root element must be ParameterSet"));
            }
            parse_parameter_set(&ssv, &root)?
        }
        (None, Some(values)) => {
            let mut all = Vec::new();
            for set in values.children_named("ParameterSet") {
                all.extend(parse_parameter_set(doc, set)?);
            }
            all
        }
        (None, None) => Vec::new(),
    };
    if !prefix.is_empty() {
        for p in &mut parameters {
            p.name.insert_str(0, prefix);
        }
    }
    Ok(parameters)
}

fn parse_parameter_set(doc: &Doc, set: &Node) -> Result<Vec<ParameterDecl>, SspError> {
    let mut out = Vec::new();
    for list in set.children_named("Parameters") {
        for p in list.children_named("Parameter") {
            let name = doc.required_name(p, "name")?;
            let mut found = None;
            for v in &p.children {
                let value = match v.name.as_str() {
                    "Real" => {
                        let text = doc.required(v, "value")?;
                        let x = text
                            .trim()
                            .parse::<f64>()
                            .map_err(|_| doc.bad_value(v, "value", text, "a number"))?;
                        (ParameterValue::Real(x), v.attr("unit").map(str::to_string))
                    }
                    "Integer" => {
                        let text = doc.required(v, "value")?;
                        let i = text
                            .trim()
                            .parse::<i64>()
                            .map_err(|_| doc.bad_value(v, "value", text, "an integer"))?;
                        (ParameterValue::Integer(i), None)
                    }
                    "Boolean" => {
                        let text = doc.required(v, "value")?;
                        let b = parse_bool(text)
                            .ok_or_else(|| doc.bad_value(v, "value", text, "true or false"))?;
                        (ParameterValue::Boolean(b), None)
                    }
                    "String" => (
                        ParameterValue::String(doc.required(v, "value")?.to_string()),
                        None,
                    ),
                    "Enumeration" => (
                        ParameterValue::Enumeration(doc.required(v, "value")?.to_string()),
                        None,
                    ),
                    "Binary" => {
                        return Err(doc.invalid(v, "Binary parameter values are not supported"))
                    }
                    _ => continue,
                };
                if found.is_some() {
                    return Err(doc.invalid(p, "more than one value element in the parameter"));
                }
                found = Some(value);
            }
            let (value, unit) = found.ok_or_else(|| {
                doc.invalid(
                    p,
                    "no value element (ssv:Real, ssv:Integer, ssv:Boolean, ssv:String or ssv:Enumeration)",
                )
            })?;
            out.push(ParameterDecl { name, value, unit });
        }
    }
    Ok(out)
}

/// Writes an `.ssp` archive at `out`: `ssd_text` as `SystemStructure.ssd` plus each
/// `(entry name, file)` of `resources` (e.g. `("resources/Pid.fmu", path)`). Entry names must be
/// relative `/`-separated paths without `..`; `.fmu` and `.zip` files are stored uncompressed,
/// everything else deflated.
pub fn write_ssp(ssd_text: &str, resources: &[(&str, &Path)], out: &Path) -> Result<(), SspError> {
    use zip::write::SimpleFileOptions;
    use zip::{CompressionMethod, ZipWriter};

    let io_error = |file: &Path, source| SspError::Io {
        file: file.to_path_buf(),
        source,
    };
    let zip_error = |e: zip::result::ZipError| SspError::Io {
        file: out.to_path_buf(),
        source: io::Error::other(e.to_string()),
    };
    let unsafe_name = |entry: &str, reason| {
        SspError::Archive(ArchiveError::UnsafeEntry {
            archive: out.to_path_buf(),
            entry: entry.to_string(),
            reason,
        })
    };
    // Check everything before creating the file.
    let mut seen = vec![SSD_ENTRY];
    for (entry, path) in resources {
        archive::check_entry_name(entry).map_err(|reason| unsafe_name(entry, reason))?;
        if entry.ends_with('/') {
            return Err(unsafe_name(
                entry,
                "a resource must be a file, not a folder",
            ));
        }
        if seen.contains(entry) {
            return Err(unsafe_name(entry, "duplicate entry name"));
        }
        seen.push(entry);
        if !path.is_file() {
            return Err(io_error(
                path,
                io::Error::new(
                    io::ErrorKind::NotFound,
                    format!("no such file for entry {entry:?}"),
                ),
            ));
        }
    }
    let file = fs::File::create(out).map_err(|e| io_error(out, e))?;
    let mut zip = ZipWriter::new(io::BufWriter::new(file));
    let deflated = SimpleFileOptions::default().compression_method(CompressionMethod::Deflated);
    let stored = SimpleFileOptions::default().compression_method(CompressionMethod::Stored);
    zip.start_file(SSD_ENTRY, deflated).map_err(zip_error)?;
    zip.write_all(ssd_text.as_bytes())
        .map_err(|e| io_error(out, e))?;
    for (entry, path) in resources {
        let lower = entry.to_ascii_lowercase();
        let options = if lower.ends_with(".fmu") || lower.ends_with(".zip") {
            stored
        } else {
            deflated
        };
        zip.start_file(*entry, options).map_err(zip_error)?;
        let mut input = fs::File::open(path).map_err(|e| io_error(path, e))?;
        io::copy(&mut input, &mut zip).map_err(|e| io_error(path, e))?;
    }
    let mut writer = zip.finish().map_err(zip_error)?;
    writer.flush().map_err(|e| io_error(out, e))?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="pair"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssd:System name="top">
    <ssd:Elements>
      <ssd:Component name="gen" source="resources/Gen.fmu">
        <ssd:Connectors>
          <ssd:Connector name="out" kind="output"><ssc:Real unit="m"/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
      <ssd:Component name="gain" source="resources/Gain.fmu">
        <ssd:Connectors>
          <ssd:Connector name="in" kind="input"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="k" kind="parameter"><ssc:Real/></ssd:Connector>
          <ssd:Connector name="n" kind="parameter"><ssc:Integer/></ssd:Connector>
          <ssd:Connector name="on" kind="parameter"><ssc:Boolean/></ssd:Connector>
          <ssd:Connector name="label" kind="parameter"><ssc:String/></ssd:Connector>
          <ssd:Connector name="mode" kind="parameter"><ssc:Enumeration name="Mode"/></ssd:Connector>
          <ssd:Connector name="y" kind="calculatedParameter"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="gainParams">
                <ssv:Parameters>
                  <ssv:Parameter name="k"><ssv:Real value="2.5" unit="m"/></ssv:Parameter>
                  <ssv:Parameter name="n"><ssv:Integer value="-3"/></ssv:Parameter>
                  <ssv:Parameter name="on"><ssv:Boolean value="true"/></ssv:Parameter>
                  <ssv:Parameter name="label"><ssv:String value="a &amp; b"/></ssv:Parameter>
                  <ssv:Parameter name="mode"><ssv:Enumeration value="fast"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="gen" startConnector="out" endElement="gain" endConnector="in"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0.0" stopTime="1.5"/>
</ssd:SystemStructureDescription>
"#;

    fn parse(text: &str) -> Result<SystemStructure, SspError> {
        SystemStructure::parse(text, Path::new("test.ssd"), Path::new("/base"))
    }

    /// A system with a system connector `ext` and one component `c` (connectors `u` in, `y`
    /// out); `extra_component`, `extra_system` and `extra_root` are spliced into the component,
    /// the System and the root.
    fn wrap(extra_component: &str, extra_system: &str, extra_root: &str) -> String {
        format!(
            r#"<SystemStructureDescription version="1.0" name="w">
  <System name="s">
    <Connectors><Connector name="ext" kind="input"><Real/></Connector></Connectors>
    <Elements>
      <Component name="c" source="resources/C.fmu">
        <Connectors>
          <Connector name="u" kind="input"><Real/></Connector>
          <Connector name="y" kind="output"><Real/></Connector>
        </Connectors>
        {extra_component}
      </Component>
    </Elements>
    {extra_system}
  </System>
  {extra_root}
</SystemStructureDescription>"#
        )
    }

    #[test]
    fn parses_a_minimal_description() {
        let s = parse(MINIMAL).unwrap();
        assert_eq!(s.name, "pair");
        assert_eq!(s.file, Path::new("test.ssd"));
        assert_eq!(s.base_dir, Path::new("/base"));
        assert_eq!(s.components.len(), 2);
        let gen = &s.components[0];
        assert_eq!(gen.name, "gen");
        assert_eq!(gen.source, "resources/Gen.fmu");
        assert_eq!(
            gen.connectors,
            vec![ConnectorDecl {
                name: "out".into(),
                kind: ConnectorKind::Output,
                value_type: ConnectorType::Real {
                    unit: Some("m".into())
                },
            }]
        );
        let gain = s.component("gain").unwrap();
        let kinds: Vec<_> = gain.connectors.iter().map(|c| c.kind).collect();
        assert_eq!(
            kinds,
            [
                ConnectorKind::Input,
                ConnectorKind::Parameter,
                ConnectorKind::Parameter,
                ConnectorKind::Parameter,
                ConnectorKind::Parameter,
                ConnectorKind::Parameter,
                ConnectorKind::CalculatedParameter
            ]
        );
        assert_eq!(gain.connectors[2].value_type, ConnectorType::Integer);
        assert_eq!(gain.connectors[3].value_type, ConnectorType::Boolean);
        assert_eq!(gain.connectors[4].value_type, ConnectorType::String);
        assert_eq!(gain.connectors[5].value_type, ConnectorType::Enumeration);
        let values: Vec<_> = gain
            .parameters
            .iter()
            .map(|p| (p.name.as_str(), p.value.clone(), p.unit.as_deref()))
            .collect();
        assert_eq!(
            values,
            [
                ("k", ParameterValue::Real(2.5), Some("m")),
                ("n", ParameterValue::Integer(-3), None),
                ("on", ParameterValue::Boolean(true), None),
                ("label", ParameterValue::String("a & b".into()), None),
                ("mode", ParameterValue::Enumeration("fast".into()), None),
            ]
        );
        assert_eq!(
            s.connections,
            vec![ConnectionDecl {
                start_element: Some("gen".into()),
                start_connector: "out".into(),
                end_element: Some("gain".into()),
                end_connector: "in".into(),
                transformation: None,
            }]
        );
        assert_eq!(
            s.default_experiment,
            Some(DefaultExperimentDecl {
                start_time: Some(0.0),
                stop_time: Some(1.5)
            })
        );
        assert_eq!(s.master, MasterSettings::default());
        assert!(s.units.is_empty());
    }

    #[test]
    fn matches_local_names_whatever_the_prefix() {
        let renamed = MINIMAL
            .replace("ssd:", "d:")
            .replace("xmlns:ssd", "xmlns:d")
            .replace("ssv:", "")
            .replace("xmlns:ssv=", "xmlns=");
        assert_eq!(parse(&renamed).unwrap(), parse(MINIMAL).unwrap());
    }

    #[test]
    fn parses_units() {
        let text = wrap(
            "",
            "",
            r#"<ssc:Units xmlns:ssc="urn:x">
                 <ssc:Unit name="bar"><ssc:BaseUnit kg="1" m="-1" s="-2" factor="1e5"/></ssc:Unit>
                 <ssc:Unit name="degC"><ssc:BaseUnit K="1" offset="273.15"/></ssc:Unit>
                 <ssc:Unit name="rad/s"><ssc:BaseUnit s="-1" rad="1"/></ssc:Unit>
                 <ssc:Unit name="all"><ssc:BaseUnit kg="1" m="2" s="3" A="4" K="5" mol="6" cd="7" rad="8"/></ssc:Unit>
               </ssc:Units>"#,
        );
        let s = parse(&text).unwrap();
        assert_eq!(s.units.len(), 4);
        assert_eq!(
            s.unit("bar").unwrap().base,
            BaseUnit {
                kg: 1,
                m: -1,
                s: -2,
                factor: 1e5,
                ..BaseUnit::default()
            }
        );
        assert_eq!(
            s.unit("degC").unwrap().base,
            BaseUnit {
                K: 1,
                offset: 273.15,
                ..BaseUnit::default()
            }
        );
        let all = s.unit("all").unwrap().base;
        assert_eq!(
            [all.kg, all.m, all.s, all.A, all.K, all.mol, all.cd, all.rad],
            [1, 2, 3, 4, 5, 6, 7, 8]
        );
        assert_eq!((all.factor, all.offset), (1.0, 0.0));

        let bad = wrap(
            "",
            "",
            r#"<Units><Unit name="x"><BaseUnit m="one"/></Unit></Units>"#,
        );
        let err = parse(&bad).unwrap_err().to_string();
        assert!(
            err.contains("BaseUnit") && err.contains("`m`") && err.contains("\"one\""),
            "{err}"
        );
    }

    #[test]
    fn parses_connections_with_transformations_and_system_connectors() {
        let text = wrap(
            "",
            r#"<Connections>
                 <Connection startElement="c" startConnector="y" endElement="c" endConnector="u">
                   <ssc:LinearTransformation xmlns:ssc="urn:x" factor="0.001" offset="-2"/>
                 </Connection>
                 <Connection startConnector="ext" endElement="c" endConnector="u">
                   <LinearTransformation offset="1"/>
                 </Connection>
               </Connections>"#,
            "",
        );
        let s = parse(&text).unwrap();
        assert_eq!(
            s.connections[0].transformation,
            Some(LinearTransformation {
                factor: 0.001,
                offset: -2.0
            })
        );
        assert_eq!(s.connections[1].start_element, None);
        assert_eq!(s.connections[1].start_connector, "ext");
        assert_eq!(
            s.connections[1].transformation,
            Some(LinearTransformation {
                factor: 1.0,
                offset: 1.0
            })
        );

        for (connection, needle) in [
            (
                r#"<Connection startElement="nope" startConnector="y" endElement="c" endConnector="u"/>"#,
                "startElement",
            ),
            (
                r#"<Connection startElement="c" startConnector="zz" endElement="c" endConnector="u"/>"#,
                "startConnector",
            ),
            (
                r#"<Connection startElement="c" startConnector="y" endConnector="u"/>"#,
                "endConnector",
            ),
            (
                r#"<Connection startElement="c" startConnector="y" endElement="c" endConnector="u"><LinearTransformation factor="x"/></Connection>"#,
                "factor",
            ),
        ] {
            let text = wrap("", &format!("<Connections>{connection}</Connections>"), "");
            let err = parse(&text).unwrap_err().to_string();
            assert!(err.contains("test.ssd:") && err.contains(needle), "{err}");
        }
    }

    #[test]
    fn reads_ssv_bindings_with_prefix_in_document_order() {
        let dir = tempfile::tempdir().unwrap();
        fs::create_dir(dir.path().join("resources")).unwrap();
        fs::write(
            dir.path().join("resources/c.ssv"),
            r#"<?xml version="1.0"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="set">
  <ssv:Parameters>
    <ssv:Parameter name="gain"><ssv:Real value="3"/></ssv:Parameter>
    <ssv:Parameter name="count"><ssv:Integer value="7"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>"#,
        )
        .unwrap();
        let bindings = r#"<ParameterBindings>
            <ParameterBinding><ParameterValues><ParameterSet version="1.0" name="a"><Parameters>
              <Parameter name="p.gain"><Real value="1"/></Parameter>
              <Parameter name="other"><Boolean value="0"/></Parameter>
            </Parameters></ParameterSet></ParameterValues></ParameterBinding>
            <ParameterBinding source="resources/c.ssv" prefix="p."/>
          </ParameterBindings>"#;
        let text = wrap(bindings, "", "");
        let s = SystemStructure::parse(&text, &dir.path().join("x.ssd"), dir.path()).unwrap();
        let params = &s.components[0].parameters;
        assert_eq!(
            params
                .iter()
                .map(|p| (p.name.as_str(), p.value.clone()))
                .collect::<Vec<_>>(),
            [
                ("p.gain", ParameterValue::Real(3.0)),
                ("other", ParameterValue::Boolean(false)),
                ("p.count", ParameterValue::Integer(7)),
            ]
        );

        // A missing .ssv is an error naming it.
        let text = wrap(
            r#"<ParameterBindings><ParameterBinding source="resources/missing.ssv"/></ParameterBindings>"#,
            "",
            "",
        );
        let err = SystemStructure::parse(&text, Path::new("x.ssd"), dir.path())
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("missing.ssv") && err.contains("ParameterBinding"),
            "{err}"
        );

        // An error inside the .ssv names the .ssv file.
        fs::write(
            dir.path().join("resources/bad.ssv"),
            "<ParameterSet version=\"1.0\" name=\"b\"><Parameters>\n<Parameter name=\"q\"><Integer value=\"1.5\"/></Parameter></Parameters></ParameterSet>",
        )
        .unwrap();
        let text = wrap(
            r#"<ParameterBindings><ParameterBinding source="resources/bad.ssv"/></ParameterBindings>"#,
            "",
            "",
        );
        let err = SystemStructure::parse(&text, Path::new("x.ssd"), dir.path())
            .unwrap_err()
            .to_string();
        assert!(
            err.contains("bad.ssv:2:") && err.contains("\"1.5\""),
            "{err}"
        );
    }

    const MASTER: &str = r#"<ssd:Annotations xmlns:ssd="urn:d" xmlns:ssc="urn:c">
          <ssc:Annotation type="com.example.other"><Master algorithm="ignored"/></ssc:Annotation>
          <ssc:Annotation type="org.exosim.master">
            <ex:Master xmlns:ex="urn:exosim" algorithm="gauss-seidel" stepSize="1e-3" tolerance="1e-6"
                maxIterations="10" minStep="1e-6" maxStep="0.01" coupling="hermite" order=" c  c ">
              <ex:Rate component="c" factor="10"/>
            </ex:Master>
          </ssc:Annotation>
        </ssd:Annotations>"#;

    fn expected_master() -> MasterSettings {
        MasterSettings {
            algorithm: Some("gauss-seidel".into()),
            step_size: Some(1e-3),
            tolerance: Some(1e-6),
            max_iterations: Some(10),
            hermite_coupling: Some(true),
            min_step: Some(1e-6),
            max_step: Some(0.01),
            order: vec!["c".into(), "c".into()],
            rates: vec![("c".into(), 10)],
        }
    }

    #[test]
    fn reads_the_master_annotation_on_the_system_or_the_root() {
        let on_system = parse(&wrap("", MASTER, "")).unwrap();
        assert_eq!(on_system.master, expected_master());
        let on_root = parse(&wrap("", "", MASTER)).unwrap();
        assert_eq!(on_root.master, expected_master());
        let both = parse(&wrap("", MASTER, MASTER)).unwrap_err().to_string();
        assert!(both.contains("second master annotation"), "{both}");
        let others_only = wrap(
            "",
            r#"<Annotations><Annotation type="x.y"><Anything/></Annotation></Annotations>"#,
            "",
        );
        assert_eq!(
            parse(&others_only).unwrap().master,
            MasterSettings::default()
        );
    }

    #[test]
    fn rejects_bad_master_settings() {
        for (master, needle) in [
            (r#"<Master stepSize="-1"/>"#, "stepSize"),
            (r#"<Master stepSize="fast"/>"#, "\"fast\""),
            (r#"<Master maxIterations="-2"/>"#, "maxIterations"),
            (r#"<Master coupling="cubic"/>"#, "coupling"),
            (r#"<Master stepsize="1"/>"#, "stepsize"),
            (r#"<Master minStep="1" maxStep="0.1"/>"#, "minStep"),
            (
                r#"<Master><Rate component="c" factor="0"/></Master>"#,
                "factor",
            ),
            (r#"<Master><Rate factor="2"/></Master>"#, "component"),
            (r#"<Master order="c ghost"/>"#, "\"ghost\""),
            (
                r#"<Master><Rate component="ghost" factor="2"/></Master>"#,
                "\"ghost\"",
            ),
        ] {
            let annotations = format!(
                r#"<Annotations><Annotation type="org.exosim.master">{master}</Annotation></Annotations>"#
            );
            let err = parse(&wrap("", &annotations, "")).unwrap_err().to_string();
            assert!(err.contains("Master") || err.contains("Rate"), "{err}");
            assert!(err.contains(needle), "{needle}: {err}");
        }
    }

    #[test]
    fn malformed_xml_names_file_line_and_column() {
        let text = "<SystemStructureDescription name=\"x\">\n  <System name=\"s\">\n    <Elements>\n  </System>\n</SystemStructureDescription>";
        let err = parse(text).unwrap_err();
        assert!(matches!(err, SspError::Xml { .. }), "{err}");
        let msg = err.to_string();
        assert!(msg.starts_with("test.ssd:4:"), "{msg}");

        let unclosed = "<SystemStructureDescription name=\"x\">\n<System name=\"s\">";
        let msg = parse(unclosed).unwrap_err().to_string();
        assert!(
            msg.starts_with("test.ssd:") && msg.contains("not closed"),
            "{msg}"
        );

        let garbage = "<SystemStructureDescription name=\"x\">\n  <System name=\"s\" name=\"t\"/>";
        let msg = parse(garbage).unwrap_err().to_string();
        assert!(
            msg.starts_with("test.ssd:2:") && msg.contains("duplicate"),
            "{msg}"
        );
        assert!(!msg.contains("position"), "{msg}");

        assert!(parse("").is_err());
        assert!(parse("not xml at all").is_err());
    }

    #[test]
    fn missing_required_attributes_are_named() {
        let cases = [
            (
                MINIMAL.replace(r#" name="pair""#, ""),
                "SystemStructureDescription",
                "name",
            ),
            (
                MINIMAL.replace(r#" source="resources/Gen.fmu""#, ""),
                "Component name=\"gen\"",
                "source",
            ),
            (
                MINIMAL.replace(r#" kind="output""#, ""),
                "Connector name=\"out\"",
                "kind",
            ),
            (
                MINIMAL.replace(r#" endConnector="in""#, ""),
                "Connection",
                "endConnector",
            ),
            (
                MINIMAL.replace(r#"<ssv:Real value="2.5" unit="m"/>"#, "<ssv:Real/>"),
                "Real",
                "value",
            ),
        ];
        for (text, element, attribute) in cases {
            let err = match parse(&text) {
                Ok(_) => panic!("{element} {attribute} parsed"),
                Err(e) => e,
            };
            assert!(matches!(err, SspError::MissingAttribute { .. }), "{err}");
            let msg = err.to_string();
            assert!(
                msg.starts_with("test.ssd:")
                    && msg.contains(element)
                    && msg.contains(&format!("`{attribute}`")),
                "{msg}"
            );
        }
        let bad_kind = MINIMAL.replace(r#"kind="output""#, r#"kind="sideways""#);
        let msg = parse(&bad_kind).unwrap_err().to_string();
        assert!(
            msg.contains("`kind`") && msg.contains("\"sideways\""),
            "{msg}"
        );
    }

    #[test]
    fn rejects_nested_systems_and_structural_errors() {
        let nested = wrap("", "", "").replace(
            "</Elements>",
            r#"<System name="inner"><Elements/></System></Elements>"#,
        );
        let msg = parse(&nested).unwrap_err().to_string();
        assert!(
            msg.contains("nested systems are not supported") && msg.contains("\"inner\""),
            "{msg}"
        );
        let duplicate = MINIMAL.replace(r#"name="gain""#, r#"name="gen""#);
        assert!(parse(&duplicate)
            .unwrap_err()
            .to_string()
            .contains("duplicate component"));
        let no_system = r#"<SystemStructureDescription name="x" version="1.0"/>"#;
        assert!(parse(no_system)
            .unwrap_err()
            .to_string()
            .contains("no System"));
        let wrong_root = r#"<fmiModelDescription/>"#;
        assert!(parse(wrong_root)
            .unwrap_err()
            .to_string()
            .contains("root element"));
        let untyped = MINIMAL.replace(r#"<ssc:Real unit="m"/>"#, "");
        assert!(parse(&untyped)
            .unwrap_err()
            .to_string()
            .contains("no type element"));
        let backwards = MINIMAL.replace(r#"stopTime="1.5""#, r#"stopTime="-1""#);
        assert!(parse(&backwards)
            .unwrap_err()
            .to_string()
            .contains("stopTime"));
    }

    #[test]
    fn ssp_round_trip_through_write_ssp_and_open() {
        let dir = tempfile::tempdir().unwrap();
        let fmu = dir.path().join("Gen.fmu");
        fs::write(&fmu, b"not really an fmu").unwrap();
        let ssv = dir.path().join("p.ssv");
        fs::write(
            &ssv,
            r#"<ParameterSet version="1.0" name="p"><Parameters><Parameter name="k"><Real value="4"/></Parameter></Parameters></ParameterSet>"#,
        )
        .unwrap();
        let text = MINIMAL.replace(
            "<ssd:ParameterBinding>",
            r#"<ssd:ParameterBinding source="resources/p.ssv"/><ssd:ParameterBinding>"#,
        );
        let ssp = dir.path().join("pair.ssp");
        write_ssp(
            &text,
            &[("resources/Gen.fmu", &fmu), ("resources/p.ssv", &ssv)],
            &ssp,
        )
        .unwrap();
        let work = dir.path().join("work");
        let s = SystemStructure::open(&ssp, &work).unwrap();
        assert_eq!(s.base_dir, work);
        assert_eq!(s.file, work.join(SSD_ENTRY));
        assert_eq!(
            fs::read(work.join(&s.components[0].source)).unwrap(),
            b"not really an fmu"
        );
        // The inline binding comes later and wins over the .ssv.
        let k = s.component("gain").unwrap().parameters[0].clone();
        assert_eq!((k.name.as_str(), k.value), ("k", ParameterValue::Real(2.5)));
        let parsed =
            parse(&text.replace(r#"<ssd:ParameterBinding source="resources/p.ssv"/>"#, ""))
                .unwrap();
        assert_eq!(s.components, parsed.components);

        // A bare .ssd: base_dir is its folder.
        let ssd = dir.path().join("plain.ssd");
        fs::write(&ssd, MINIMAL).unwrap();
        let plain = SystemStructure::open(&ssd, &dir.path().join("unused")).unwrap();
        assert_eq!(plain.base_dir, dir.path());
        assert!(!dir.path().join("unused").exists());

        // Bad resource names and missing files are refused before anything is written.
        let out = dir.path().join("bad.ssp");
        assert!(write_ssp(MINIMAL, &[("../x.fmu", &fmu)], &out).is_err());
        let err = write_ssp(
            MINIMAL,
            &[("resources/x.fmu", &dir.path().join("nope"))],
            &out,
        )
        .unwrap_err()
        .to_string();
        assert!(err.contains("nope"), "{err}");
        assert!(!out.exists());
        let err = SystemStructure::open(&dir.path().join("absent.ssd"), &work)
            .unwrap_err()
            .to_string();
        assert!(err.contains("absent.ssd"), "{err}");
    }
}
