//! The coupled system as an SSP 1.0 package, `target/fmu/EpsRackForceEstimation.ssp`:
//! `SystemStructure.ssd` with both FMUs as components, the plant-to-observer connections and the
//! system connectors T_ha, T_em_ref, F_r (inputs) and F_r_est (output); the FMUs and the named
//! parameter sets (SSV) under `resources/`. Each set is one SSV per component,
//! `resources/<set>/<Model>.ssv`, holding only that component's names: an SSP importer may treat
//! a bound parameter that the component lacks as an error (OMSimulator does). The observer's
//! physical parameters carry the plant's names and defaults, so both files of a set agree where
//! they overlap.

use std::fmt::Write as _;

use eps_fmu::fmi::{Causality, ModelInfo, VarType, Variable};
use eps_fmu::model_description::{escape, unit_definition};

pub const SSP_NAME: &str = "EpsRackForceEstimation";
const NS: &str = r#"xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon""#;

/// A named parameter set: overrides of the FMUs' start values, with what it represents.
pub struct ParameterSet {
    pub name: &'static str,
    pub description: &'static str,
    pub overrides: &'static [(&'static str, f64)],
}

pub const PARAMETER_SETS: &[ParameterSet] = &[
    ParameterSet {
        name: "nominal",
        description: "Mid-size car rack-assist EPS: the nominal parameter set (shared/spec/nominal-parameters.toml)",
        overrides: &[],
    },
    ParameterSet {
        name: "suv_heavy_rack",
        description: "Heavier SUV front axle: 40 % more rack and wheel inertia, stronger linkage growth, more rack friction and a larger motor (friction of the observer's 1-mass model referred accordingly)",
        overrides: &[
            ("m_r", 7.0), ("J_wh", 2.8), ("i_li2", 300.0), ("F_c_r", 260.0), ("F_s_r", 390.0),
            ("b_r", 420.0), ("T_em_max", 7.0),
            // referred to the rotor: F_c_r / i_APA + T_c_ba / i_be + T_c_ro
            ("T_c_1m", 260.0 / 2468.4 + 0.05 / 2.75 + 0.02), ("T_s_1m", 390.0 / 2468.4 + 0.07 / 2.75 + 0.03),
            ("b_1m", 420.0 / (2468.4 * 2468.4) + 1e-4 / (2.75 * 2.75) + 5e-5),
        ],
    },
    ParameterSet {
        name: "worn_gear",
        description: "Worn, high-friction gear: twice the Coulomb and static friction of rack, ball nut and rotor, softer ball screw and belt",
        overrides: &[
            ("F_c_r", 400.0), ("F_s_r", 600.0), ("T_c_ba", 0.1), ("T_s_ba", 0.14), ("T_c_ro", 0.04),
            ("T_s_ro", 0.06), ("c_sc", 3.0e7), ("c_be", 7.0e3),
            ("T_c_1m", 400.0 / 2468.4 + 0.1 / 2.75 + 0.04), ("T_s_1m", 600.0 / 2468.4 + 0.14 / 2.75 + 0.06),
        ],
    },
    ParameterSet {
        name: "ideal_sensors",
        description: "The nominal steering, the extended observer's weights for exact angle and speed signals (a simulation, or a rig with a fine encoder), found by validation/tuning.py; with a quantised angle sensor keep the defaults",
        overrides: IDEAL_SENSOR_WEIGHTS,
    },
];

/// The extended observer's weights for ideal sensors: `validation/tuning.py --objective nominal`
/// with the measurement weights held at the defaults of then (only the ratio of process to
/// measurement noise matters), 2026-12-15. Those measurement weights and the stick noise it was
/// measured with are part of the set, since the defaults have moved on.
pub const IDEAL_SENSOR_WEIGHTS: &[(&str, f64)] = &[
    ("sigma_w_xm", 1.07e-10),
    ("sigma_w_vm", 3.17e-3),
    ("sigma_w_xr", 1.08e-11),
    ("sigma_w_vr", 3.39e-3),
    ("sigma_w_Fr", 121.0),
    ("sigma_w_dFr", 3.09e4),
    ("sigma_v_phi_2", 5e-5),
    ("sigma_v_omega_2", 0.5),
    ("sigma_v_stick", 2e-4),
];

/// `<ssv:Real value=".." unit=".."/>` with a value (SSV), `<ssc:Real unit=".."/>` without (ssd).
fn type_element(v: &Variable, value: Option<f64>) -> String {
    let name = match v.ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    };
    let unit =
        if v.ty == VarType::Real && !v.unit.is_empty() { format!(r#" unit="{}""#, v.unit) } else { String::new() };
    match value {
        Some(x) => {
            let text = match v.ty {
                VarType::Integer => format!("{}", x as i64),
                VarType::Boolean => format!("{}", x != 0.0),
                _ => format!("{x}"),
            };
            format!(r#"<ssv:{name} value="{text}"{unit}/>"#)
        }
        None => format!("<ssc:{name}{unit}/>"),
    }
}

fn units_xml(units: &mut Vec<&'static str>, indent: &str, wrapper: &str) -> String {
    units.sort_unstable();
    units.dedup();
    let mut x = format!("{indent}<{wrapper}>\n");
    for unit in units.iter() {
        let (base, _) = unit_definition(unit);
        let exps: String = base.iter().map(|(b, e)| format!(r#" {b}="{e}""#)).collect();
        writeln!(x, r#"{indent}  <ssc:Unit name="{unit}"><ssc:BaseUnit{exps}/></ssc:Unit>"#).unwrap();
    }
    writeln!(x, "{indent}</{wrapper}>").unwrap();
    x
}

/// The parameters of a set: every parameter of every model, by name, start value overridden.
pub fn parameters(models: &[&'static ModelInfo], set: &ParameterSet) -> Vec<(&'static Variable, f64)> {
    let mut out: Vec<(&'static Variable, f64)> = Vec::new();
    for info in models {
        for v in info.variables.iter().filter(|v| v.causality == Causality::Parameter) {
            if let Some((other, _)) = out.iter().find(|(o, _)| o.name == v.name) {
                assert_eq!(other.start, v.start, "{} has different defaults in the two FMUs", v.name);
                continue;
            }
            let value = set.overrides.iter().find(|(n, _)| *n == v.name).map_or(v.start, |o| o.1);
            out.push((v, value));
        }
    }
    for (name, _) in set.overrides {
        assert!(out.iter().any(|(v, _)| v.name == *name), "parameter set {}: unknown parameter {name}", set.name);
    }
    out
}

/// The path of a set's SSV for one component, inside the SSP and under parameter-sets/.
pub fn ssv_path(set: &ParameterSet, model: &ModelInfo) -> String {
    format!("{}/{}.ssv", set.name, model.model_identifier)
}

/// The SSV of one component: the parameters `model` has, with the set's values.
pub fn ssv(models: &[&'static ModelInfo], model: &'static ModelInfo, set: &ParameterSet) -> String {
    let params: Vec<_> =
        parameters(models, set).into_iter().filter(|(v, _)| model.variables.iter().any(|m| m.name == v.name)).collect();
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<ssv:ParameterSet {NS} xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{}" description="{}">"#,
        set.name,
        escape(set.description)
    )
    .unwrap();
    writeln!(x, "  <ssv:Parameters>").unwrap();
    for (v, value) in &params {
        writeln!(x, r#"    <ssv:Parameter name="{}">{}</ssv:Parameter>"#, v.name, type_element(v, Some(*value)))
            .unwrap();
    }
    writeln!(x, "  </ssv:Parameters>").unwrap();
    let mut units: Vec<&'static str> =
        params.iter().filter(|(v, _)| v.ty == VarType::Real && !v.unit.is_empty()).map(|(v, _)| v.unit).collect();
    x.push_str(&units_xml(&mut units, "  ", "ssv:Units"));
    writeln!(x, "</ssv:ParameterSet>").unwrap();
    x
}

/// Connections of the system: (start element, start connector, end element, end connector);
/// an empty element is the system itself.
pub const CONNECTIONS: &[(&str, &str, &str, &str)] = &[
    ("", "T_ha", "plant", "T_ha"),
    ("", "T_em_ref", "plant", "T_em_ref"),
    ("", "F_r", "plant", "F_r"),
    ("", "T_em_ref", "observer", "T_em"),
    ("plant", "T_sen", "observer", "T_sen"),
    ("plant", "phi_ro", "observer", "phi_ro"),
    ("plant", "omega_ro", "observer", "omega_ro"),
    ("observer", "F_r_est", "", "F_r_est"),
];

fn variable(info: &ModelInfo, name: &str) -> &'static Variable {
    info.variables.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{} has no {name}", info.model_identifier))
}

pub fn ssd(plant: &'static ModelInfo, observer: &'static ModelInfo) -> String {
    let nominal = &PARAMETER_SETS[0];
    let components = [("plant", plant), ("observer", observer)];
    let mut units: Vec<&'static str> = Vec::new();
    let mut x = String::new();
    writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#).unwrap();
    writeln!(
        x,
        r#"<ssd:SystemStructureDescription {NS} xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="{SSP_NAME}" generationTool="eps-fmu packaging">"#
    )
    .unwrap();
    writeln!(x, r#"  <ssd:System name="{SSP_NAME}" description="Rack-assist EPS plant with the rack force observer fed by its sensors">"#).unwrap();
    writeln!(x, "    <ssd:Connectors>").unwrap();
    for (kind, name, info) in [
        ("input", "T_ha", plant),
        ("input", "T_em_ref", plant),
        ("input", "F_r", plant),
        ("output", "F_r_est", observer),
    ] {
        let v = variable(info, name);
        units.push(v.unit);
        writeln!(
            x,
            r#"      <ssd:Connector name="{name}" kind="{kind}" description="{}">{}</ssd:Connector>"#,
            escape(v.description),
            type_element(v, None)
        )
        .unwrap();
    }
    writeln!(x, "    </ssd:Connectors>").unwrap();
    writeln!(x, "    <ssd:Elements>").unwrap();
    for (element, info) in components {
        writeln!(
            x,
            r#"      <ssd:Component name="{element}" type="application/x-fmu-sharedlibrary" source="resources/{}.fmu">"#,
            info.model_identifier
        )
        .unwrap();
        writeln!(x, "        <ssd:Connectors>").unwrap();
        for v in info.variables.iter() {
            let kind = match v.causality {
                Causality::Input => "input",
                Causality::Output => "output",
                Causality::Parameter => "parameter",
                _ => continue,
            };
            let used = v.causality == Causality::Parameter
                || CONNECTIONS.iter().any(|c| (c.0 == element && c.1 == v.name) || (c.2 == element && c.3 == v.name));
            if !used {
                continue;
            }
            if v.ty == VarType::Real && !v.unit.is_empty() {
                units.push(v.unit);
            }
            writeln!(
                x,
                r#"          <ssd:Connector name="{}" kind="{kind}">{}</ssd:Connector>"#,
                v.name,
                type_element(v, None)
            )
            .unwrap();
        }
        writeln!(x, "        </ssd:Connectors>").unwrap();
        writeln!(x, "        <ssd:ParameterBindings>").unwrap();
        writeln!(
            x,
            r#"          <ssd:ParameterBinding type="application/x-ssp-parameter-set" source="resources/{}"/>"#,
            ssv_path(nominal, info)
        )
        .unwrap();
        writeln!(x, "        </ssd:ParameterBindings>").unwrap();
        writeln!(x, "      </ssd:Component>").unwrap();
    }
    writeln!(x, "    </ssd:Elements>").unwrap();
    writeln!(x, "    <ssd:Connections>").unwrap();
    for (se, sc, ee, ec) in CONNECTIONS {
        let start = if se.is_empty() { String::new() } else { format!(r#"startElement="{se}" "#) };
        let end = if ee.is_empty() { String::new() } else { format!(r#"endElement="{ee}" "#) };
        writeln!(x, r#"      <ssd:Connection {start}startConnector="{sc}" {end}endConnector="{ec}"/>"#).unwrap();
    }
    writeln!(x, "    </ssd:Connections>").unwrap();
    writeln!(x, "  </ssd:System>").unwrap();
    units.retain(|u| !u.is_empty());
    x.push_str(&units_xml(&mut units, "  ", "ssd:Units"));
    writeln!(x, r#"  <ssd:DefaultExperiment startTime="0" stopTime="10"/>"#).unwrap();
    writeln!(x, "</ssd:SystemStructureDescription>").unwrap();
    x
}
