//! modelDescription.xml written from a model's [`ModelInfo`], for FMI 2.0 and FMI 3.0: the
//! variable table is the single source of truth, so the XML and the binary cannot disagree on
//! names, value references, types, causality, variability or start values. The committed files
//! under `modelDescription/` (FMI 2.0) and `modelDescription/fmi3/` are checked against this
//! output by packaging and by a test.

use std::fmt::Write;

use crate::fmi::logger::LAYER_CATEGORIES;
use crate::fmi::variables::{TIME, TIME_VR};
use crate::fmi::{Causality, ModelInfo, VarType, Variability, Variable};

/// Exponents of the SI base units (kg, m, s, rad) of a unit.
pub type BaseUnits = &'static [(&'static str, i32)];
/// A display unit: name and factor.
pub type DisplayUnit = Option<(&'static str, f64)>;

/// SI base-unit exponents (kg, m, s, rad) and the display unit of each unit the models use.
pub fn unit_definition(unit: &str) -> (BaseUnits, DisplayUnit) {
    const DEG: f64 = 180.0 / std::f64::consts::PI;
    match unit {
        "N.m" | "J" => (&[("kg", 1), ("m", 2), ("s", -2)], None),
        "W" => (&[("kg", 1), ("m", 2), ("s", -3)], None),
        "N" => (&[("kg", 1), ("m", 1), ("s", -2)], None),
        "N/rad" => (&[("kg", 1), ("m", 1), ("s", -2), ("rad", -1)], None),
        "N.s/rad" => (&[("kg", 1), ("m", 1), ("s", -1), ("rad", -1)], None),
        "rad" => (&[("rad", 1)], Some(("deg", DEG))),
        "rad/s" => (&[("rad", 1), ("s", -1)], Some(("deg/s", DEG))),
        "m" => (&[("m", 1)], Some(("mm", 1000.0))),
        "m/s" => (&[("m", 1), ("s", -1)], Some(("mm/s", 1000.0))),
        "kg" => (&[("kg", 1)], None),
        "kg.m2" => (&[("kg", 1), ("m", 2)], None),
        "N.m/rad" => (&[("kg", 1), ("m", 2), ("s", -2), ("rad", -1)], None),
        "N.m2/rad" => (&[("kg", 1), ("m", 3), ("s", -2), ("rad", -1)], None),
        "N.m.s/rad" => (&[("kg", 1), ("m", 2), ("s", -1), ("rad", -1)], None),
        "rad/m" => (&[("rad", 1), ("m", -1)], None),
        "rad/m3" => (&[("rad", 1), ("m", -3)], None),
        "N/m" => (&[("kg", 1), ("s", -2)], None),
        "N.s/m" => (&[("kg", 1), ("s", -1)], None),
        "s" => (&[("s", 1)], Some(("ms", 1000.0))),
        "1/s" => (&[("s", -1)], None),
        "m/rad" => (&[("m", 1), ("rad", -1)], None),
        "N/s" => (&[("kg", 1), ("m", 1), ("s", -3)], None),
        "m/(s.rad)" => (&[("m", 1), ("s", -1), ("rad", -1)], None),
        "m.s/rad" => (&[("m", 1), ("s", 1), ("rad", -1)], None),
        "N/(s.rad)" => (&[("kg", 1), ("m", 1), ("s", -3), ("rad", -1)], None),
        "Hz" => (&[("s", -1)], None),
        "rad/s2" => (&[("rad", 1), ("s", -2)], None),
        "m/s2" => (&[("m", 1), ("s", -2)], None),
        "N.m/s" => (&[("kg", 1), ("m", 2), ("s", -3)], None),
        "N/m3" => (&[("kg", 1), ("m", -2), ("s", -2)], None),
        "N.s2/m" => (&[("kg", 1)], None),
        "N.s2/rad" => (&[("kg", 1), ("m", 1), ("rad", -1)], None),
        "1" => (&[], None),
        other => panic!("unit {other} has no definition in model_description.rs"),
    }
}

/// Escapes text for an XML attribute.
pub fn escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

fn causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variability(v: &Variable) -> &'static str {
    match v.variability {
        Variability::Fixed => "fixed",
        Variability::Tunable => "tunable",
        Variability::Continuous => "continuous",
        Variability::Discrete => "discrete",
    }
}

/// A start value as the XML writes it.
pub fn start_text(v: &Variable) -> String {
    match v.ty {
        VarType::Real => format!("{}", v.start),
        VarType::Integer => format!("{}", v.start as i64),
        VarType::Boolean => (if v.start != 0.0 { "true" } else { "false" }).to_string(),
        VarType::String => String::new(),
    }
}

/// Model Exchange: the value reference of the state whose derivative `vr` is.
pub fn derivative_of(info: &ModelInfo, vr: u32) -> Option<u32> {
    info.model_exchange?.iter().find(|(_, d)| *d == vr).map(|(state, _)| *state)
}

/// Whether a variable belongs in the initial unknowns: calculated, and for a local, a state
/// derivative (FMI 2.0 sec. 2.2.8, FMI 3.0 sec. 2.4.8).
fn initial_unknown(info: &ModelInfo, vr: u32, v: &Variable) -> bool {
    v.is_calculated() && (v.causality != Causality::Local || derivative_of(info, vr).is_some())
}

/// The value references the outputs depend on: none in Co-Simulation (no direct feedthrough),
/// the continuous states with Model Exchange.
fn output_dependencies(info: &ModelInfo, to_text: impl Fn(u32) -> String) -> String {
    let mut states: Vec<u32> = info.model_exchange.unwrap_or(&[]).iter().map(|(s, _)| *s).collect();
    states.sort_unstable();
    states.dedup();
    states.into_iter().map(to_text).collect::<Vec<_>>().join(" ")
}

/// What the initial unknowns depend on: every parameter and input, as `to_text` writes a value
/// reference (FMI 2.0 by index, FMI 3.0 by value reference).
fn initial_knowns(info: &ModelInfo, to_text: impl Fn(u32) -> String) -> Vec<String> {
    (0..info.variables.len() as u32)
        .filter(|&vr| matches!(info.variables[vr as usize].causality, Causality::Parameter | Causality::Input))
        .map(to_text)
        .collect()
}

fn type_element(v: &Variable, derivative: Option<u32>) -> String {
    let mut attrs = String::new();
    if !v.is_calculated() {
        write!(attrs, " start=\"{}\"", start_text(v)).unwrap();
    }
    if let Some(state) = derivative {
        write!(attrs, " derivative=\"{}\"", state + 1).unwrap();
    }
    match v.ty {
        VarType::Real => {
            if !v.unit.is_empty() {
                write!(attrs, " unit=\"{}\"", v.unit).unwrap();
                if let (_, Some((display, _))) = unit_definition(v.unit) {
                    write!(attrs, " displayUnit=\"{display}\"").unwrap();
                }
            }
            if !v.min.is_nan() {
                write!(attrs, " min=\"{}\"", v.min).unwrap();
            }
            if !v.max.is_nan() {
                write!(attrs, " max=\"{}\"", v.max).unwrap();
            }
            format!("<Real{attrs}/>")
        }
        VarType::Integer => {
            if !v.min.is_nan() {
                write!(attrs, " min=\"{}\"", v.min as i64).unwrap();
            }
            if !v.max.is_nan() {
                write!(attrs, " max=\"{}\"", v.max as i64).unwrap();
            }
            format!("<Integer{attrs}/>")
        }
        VarType::Boolean => format!("<Boolean{attrs}/>"),
        VarType::String => format!("<String{attrs}/>"),
    }
}

/// UnitDefinitions, LogCategories and DefaultExperiment: the same in FMI 2.0 and FMI 3.0.
fn common_sections(x: &mut String, info: &ModelInfo) {
    let mut units: Vec<&str> = info.variables.iter().map(|v| v.unit).filter(|u| !u.is_empty()).collect();
    units.sort_unstable();
    units.dedup();
    writeln!(x, "  <UnitDefinitions>").unwrap();
    for unit in units {
        let (base, display) = unit_definition(unit);
        let exps: String = base.iter().map(|(b, e)| format!(" {b}=\"{e}\"")).collect();
        match display {
            Some((name, factor)) => writeln!(
                x,
                "    <Unit name=\"{unit}\"><BaseUnit{exps}/><DisplayUnit name=\"{name}\" factor=\"{factor}\"/></Unit>"
            ),
            None => writeln!(x, "    <Unit name=\"{unit}\"><BaseUnit{exps}/></Unit>"),
        }
        .unwrap();
    }
    writeln!(x, "  </UnitDefinitions>").unwrap();

    writeln!(x, "  <LogCategories>").unwrap();
    for (name, description) in LAYER_CATEGORIES.iter().chain(info.log_categories) {
        writeln!(x, "    <Category name=\"{name}\" description=\"{}\"/>", escape(description)).unwrap();
    }
    writeln!(x, "  </LogCategories>").unwrap();
    let (start, stop, tolerance, step) = info.default_experiment;
    writeln!(
        x,
        "  <DefaultExperiment startTime=\"{start}\" stopTime=\"{stop}\" tolerance=\"{tolerance}\" stepSize=\"{step}\"/>"
    )
    .unwrap();
}

/// The complete FMI 2.0 modelDescription.xml of a model.
pub fn model_description_xml(info: &ModelInfo) -> String {
    let mut x = String::new();
    writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>").unwrap();
    writeln!(x, "<!-- Generated from the variable table in src/models by the packaging crate (make model-descriptions); do not edit. -->").unwrap();
    writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\" description=\"{}\" author=\"eps-fmu developers\" version=\"{}\" generationTool=\"eps-fmu packaging\" variableNamingConvention=\"flat\" numberOfEventIndicators=\"0\">",
        info.model_name,
        info.guid,
        escape(info.description),
        env!("CARGO_PKG_VERSION")
    )
    .unwrap();
    if info.model_exchange.is_some() {
        writeln!(
            x,
            "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" completedIntegratorStepNotNeeded=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"true\"/>",
            info.model_identifier
        )
        .unwrap();
    }
    writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canHandleVariableCommunicationStepSize=\"true\" canInterpolateInputs=\"false\" maxOutputDerivativeOrder=\"0\" canRunAsynchronuously=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canNotUseMemoryManagementFunctions=\"true\" canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\" providesDirectionalDerivative=\"false\"/>",
        info.model_identifier
    )
    .unwrap();

    common_sections(&mut x, info);

    writeln!(x, "  <ModelVariables>").unwrap();
    for (vr, v) in info.variables.iter().enumerate() {
        let initial = if v.is_calculated() { " initial=\"calculated\"" } else { "" };
        writeln!(
            x,
            "    <!-- index {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{vr}\" causality=\"{}\" variability=\"{}\"{initial} description=\"{}\">\n      {}\n    </ScalarVariable>",
            vr + 1,
            v.name,
            causality(v),
            variability(v),
            escape(v.description),
            type_element(v, derivative_of(info, vr as u32))
        )
        .unwrap();
    }
    writeln!(x, "  </ModelVariables>").unwrap();

    // Outputs depend on the state only (no direct feedthrough): on no input, and with Model
    // Exchange on the continuous states. Derivatives: on everything (no list).
    // Initial unknowns: every output, calculated parameter and state derivative, depending on the
    // parameters and the inputs (the 1-mass plant's T_sen includes T_ha).
    writeln!(x, "  <ModelStructure>").unwrap();
    writeln!(x, "    <Outputs>").unwrap();
    let dependencies = output_dependencies(info, |vr| (vr + 1).to_string());
    for (vr, v) in info.variables.iter().enumerate() {
        if v.causality == Causality::Output {
            writeln!(x, "      <Unknown index=\"{}\" dependencies=\"{dependencies}\"/>", vr + 1).unwrap();
        }
    }
    writeln!(x, "    </Outputs>").unwrap();
    if let Some(states) = info.model_exchange {
        writeln!(x, "    <Derivatives>").unwrap();
        for (_, derivative) in states {
            writeln!(x, "      <Unknown index=\"{}\"/>", derivative + 1).unwrap();
        }
        writeln!(x, "    </Derivatives>").unwrap();
    }
    let knowns = initial_knowns(info, |vr| (vr + 1).to_string());
    writeln!(x, "    <InitialUnknowns>").unwrap();
    for (vr, v) in info.variables.iter().enumerate() {
        if initial_unknown(info, vr as u32, v) {
            writeln!(x, "      <Unknown index=\"{}\" dependencies=\"{}\"/>", vr + 1, knowns.join(" ")).unwrap();
        }
    }
    writeln!(x, "    </InitialUnknowns>").unwrap();
    writeln!(x, "  </ModelStructure>").unwrap();
    writeln!(x, "</fmiModelDescription>").unwrap();
    x
}

/// The FMI 3.0 name of a variable type.
pub fn fmi3_type_name(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// A variable's element in an FMI 3.0 modelDescription (`Float64`, `Int32`, `Boolean`);
/// `derivative`: the state whose derivative it is.
fn variable_element3(vr: u32, v: &Variable, derivative: Option<u32>) -> String {
    let mut attrs = format!(
        "name=\"{}\" valueReference=\"{vr}\" description=\"{}\" causality=\"{}\" variability=\"{}\"",
        v.name,
        escape(v.description),
        causality(v),
        variability(v)
    );
    if v.is_calculated() {
        attrs.push_str(" initial=\"calculated\"");
    } else if v.causality != Causality::Independent {
        write!(attrs, " start=\"{}\"", start_text(v)).unwrap();
    }
    let element = fmi3_type_name(v.ty);
    if let Some(state) = derivative {
        write!(attrs, " derivative=\"{state}\"").unwrap();
    }
    if v.ty == VarType::Real && !v.unit.is_empty() {
        write!(attrs, " unit=\"{}\"", v.unit).unwrap();
        if let (_, Some((display, _))) = unit_definition(v.unit) {
            write!(attrs, " displayUnit=\"{display}\"").unwrap();
        }
    }
    if matches!(v.ty, VarType::Real | VarType::Integer) {
        let number = |x: f64| if v.ty == VarType::Integer { format!("{}", x as i64) } else { format!("{x}") };
        if !v.min.is_nan() {
            write!(attrs, " min=\"{}\"", number(v.min)).unwrap();
        }
        if !v.max.is_nan() {
            write!(attrs, " max=\"{}\"", number(v.max)).unwrap();
        }
    }
    format!("    <{element} {attrs}/>")
}

/// The complete FMI 3.0 modelDescription.xml of a model (Co-Simulation): the same variables
/// with the same value references as the FMI 2.0 one, plus the independent variable `time`
/// (value reference [`TIME_VR`]); the GUID is the instantiation token.
pub fn model_description_xml3(info: &ModelInfo) -> String {
    let mut x = String::new();
    writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>").unwrap();
    writeln!(x, "<!-- Generated from the variable table in src/models by the packaging crate (make model-descriptions); do not edit. -->").unwrap();
    writeln!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\" description=\"{}\" author=\"eps-fmu developers\" version=\"{}\" generationTool=\"eps-fmu packaging\" variableNamingConvention=\"flat\">",
        info.model_name,
        info.guid,
        escape(info.description),
        env!("CARGO_PKG_VERSION")
    )
    .unwrap();
    if info.model_exchange.is_some() {
        writeln!(
            x,
            "  <ModelExchange modelIdentifier=\"{}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivative=\"true\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" needsCompletedIntegratorStep=\"true\" providesEvaluateDiscreteStates=\"false\"/>",
            info.model_identifier
        )
        .unwrap();
    }
    writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" needsExecutionTool=\"false\" canBeInstantiatedOnlyOncePerProcess=\"false\" canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\" providesDirectionalDerivative=\"false\" providesAdjointDerivatives=\"false\" providesPerElementDependencies=\"false\" canHandleVariableCommunicationStepSize=\"true\" maxOutputDerivativeOrder=\"0\" providesIntermediateUpdate=\"false\" mightReturnEarlyFromDoStep=\"false\" canReturnEarlyAfterIntermediateUpdate=\"false\" hasEventMode=\"true\" providesEvaluateDiscreteStates=\"false\"/>",
        info.model_identifier
    )
    .unwrap();
    common_sections(&mut x, info);
    writeln!(x, "  <ModelVariables>").unwrap();
    writeln!(x, "{}", variable_element3(TIME_VR, &TIME, None)).unwrap();
    for (vr, v) in info.variables.iter().enumerate() {
        writeln!(x, "{}", variable_element3(vr as u32, v, derivative_of(info, vr as u32))).unwrap();
    }
    writeln!(x, "  </ModelVariables>").unwrap();

    // As in FMI 2.0: outputs depend on the state only; initial unknowns on every parameter and
    // input. FMI 3.0 lists dependencies by value reference.
    writeln!(x, "  <ModelStructure>").unwrap();
    let dependencies = output_dependencies(info, |vr| vr.to_string());
    for (vr, v) in info.variables.iter().enumerate() {
        if v.causality == Causality::Output {
            writeln!(x, "    <Output valueReference=\"{vr}\" dependencies=\"{dependencies}\"/>").unwrap();
        }
    }
    for (_, derivative) in info.model_exchange.unwrap_or(&[]) {
        writeln!(x, "    <ContinuousStateDerivative valueReference=\"{derivative}\"/>").unwrap();
    }
    let knowns = initial_knowns(info, |vr| vr.to_string());
    for (vr, v) in info.variables.iter().enumerate() {
        if initial_unknown(info, vr as u32, v) {
            writeln!(x, "    <InitialUnknown valueReference=\"{vr}\" dependencies=\"{}\"/>", knowns.join(" ")).unwrap();
        }
    }
    writeln!(x, "  </ModelStructure>").unwrap();
    writeln!(x, "</fmiModelDescription>").unwrap();
    x
}
