//! The variable tables in the user's guide, generated from the models' tables (the one source of
//! truth): in `README.md` the variables a user touches, in `docs/plant.md` and `docs/observer.md`
//! every variable. `cargo run -p packaging -- --write-docs` (`make docs`) rewrites them between
//! their markers; a test fails while any of them differs from the tables.

use std::fs;
use std::path::Path;

use eps_fmu::fmi::{Causality, ModelInfo, VarType, Variable};
use eps_fmu::model_description::start_text;

/// The variables of each model that a user sets or reads, in the order the README lists them; the
/// rest (the physical parameters, the observer's weights, gains and poles) are in the model's page.
pub fn user_variables(info: &ModelInfo) -> &'static [&'static str] {
    match info.model_identifier {
        "EpsPlant" => &[
            "T_ha",
            "T_em_ref",
            "F_r",
            "T_sen",
            "x_r",
            "v_r",
            "phi_sw",
            "phi_ro",
            "omega_ro",
            "T_em",
            "F_stop",
            "E_stored",
            "W_in",
            "W_diss",
            "model_order",
            "solver",
            "rel_tol",
            "x_r_start",
            "T_t",
            "tau_em",
            "T_em_max",
            "x_r_max",
        ],
        "RackForceObserver" => &[
            "T_em",
            "T_sen",
            "phi_ro",
            "omega_ro",
            "v_x",
            "a_y",
            "omega_z",
            "F_r_est",
            "estimate_valid",
            "fault_code",
            "grip_utilisation",
            "mu_est",
            "grip_confidence",
            "F_f_est",
            "friction_scale",
            "load_share",
            "observer_model",
            "T_s",
            "T_t",
            "tau_em",
            "learn_gear",
            "fault_detection",
            "grip_estimation",
        ],
        other => panic!("no user variables listed for {other}"),
    }
}

pub fn causality(v: &Variable) -> &'static str {
    match v.causality {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculated parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
        Causality::Independent => "independent",
    }
}

fn variable(info: &ModelInfo, name: &str) -> &'static Variable {
    info.variables
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{} has no variable {name}", info.model_name))
}

fn type_name(v: &Variable) -> &'static str {
    match v.ty {
        VarType::Real => "Real",
        VarType::Integer => "Integer",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// A markdown table of `variables` (value reference, name, causality, type, unit, start, description).
fn markdown(info: &ModelInfo, variables: &[&Variable]) -> String {
    let cell = |text: &str| text.replace('|', "\\|");
    let mut out =
        String::from("| vr | name | causality | type | unit | start | description |\n|---|---|---|---|---|---|---|\n");
    for v in variables {
        let vr = info.variables.iter().position(|w| std::ptr::eq(w, *v)).expect("a variable of this model");
        let start = if v.is_calculated() { "-".to_string() } else { start_text(v) };
        let unit = if v.unit.is_empty() { "-" } else { v.unit };
        out.push_str(&format!(
            "| {vr} | `{}` | {} | {} | {unit} | {start} | {} |\n",
            v.name,
            causality(v),
            type_name(v),
            cell(v.description)
        ));
    }
    out
}

/// The README's table of `info`'s variables that a user touches.
pub fn user_table(info: &ModelInfo) -> String {
    let vars: Vec<&Variable> = user_variables(info).iter().map(|n| variable(info, n)).collect();
    markdown(info, &vars)
}

/// Every variable of `info`, in value-reference order.
pub fn full_table(info: &ModelInfo) -> String {
    let vars: Vec<&Variable> = info.variables.iter().collect();
    markdown(info, &vars)
}

/// The same table of a user's variables as HTML rows, for the FMU's documentation page.
pub fn user_table_html(info: &ModelInfo) -> String {
    use eps_fmu::model_description::escape;
    let mut rows = String::new();
    for name in user_variables(info) {
        let v = variable(info, name);
        let start = if v.is_calculated() { "-".to_string() } else { start_text(v) };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            v.name,
            causality(v),
            escape(v.unit),
            start,
            escape(v.description)
        ));
    }
    format!("<table><tr><th>name</th><th>causality</th><th>unit</th><th>start</th><th>description</th></tr>\n{rows}</table>")
}

/// One generated block: the file (relative to the workspace), its markers and its content.
pub struct Block {
    pub file: &'static str,
    pub begin: String,
    pub end: String,
    pub content: String,
}

pub fn blocks(models: &[&'static ModelInfo]) -> Vec<Block> {
    let mut out = Vec::new();
    for info in models {
        let id = info.model_identifier;
        out.push(Block {
            file: "README.md",
            begin: format!("<!-- user variables of {id}: generated by make docs -->"),
            end: format!("<!-- end of user variables of {id} -->"),
            content: user_table(info),
        });
        out.push(Block {
            file: if id == "EpsPlant" { "docs/plant.md" } else { "docs/observer.md" },
            begin: format!("<!-- variables of {id}: generated by make docs -->"),
            end: format!("<!-- end of variables of {id} -->"),
            content: full_table(info),
        });
    }
    out
}

/// `text` with the block's content between its markers, or why it cannot be.
fn replaced(text: &str, block: &Block) -> Result<String, String> {
    let (head, rest) =
        text.split_once(&block.begin).ok_or_else(|| format!("{} lacks the marker {}", block.file, block.begin))?;
    let (_, tail) =
        rest.split_once(&block.end).ok_or_else(|| format!("{} lacks the marker {}", block.file, block.end))?;
    Ok(format!("{head}{}\n{}{}{tail}", block.begin, block.content, block.end))
}

/// Writes every block into its file (`write`), or lists the files whose blocks differ.
pub fn update(root: &Path, models: &[&'static ModelInfo], write: bool) -> Result<Vec<String>, String> {
    let mut stale = Vec::new();
    for block in blocks(models) {
        let path = root.join(block.file);
        let text = fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
        let new = replaced(&text, &block)?;
        if new != text {
            if write {
                fs::write(&path, new).map_err(|e| format!("{}: {e}", path.display()))?;
                println!("wrote {} ({})", block.file, block.begin);
            } else {
                stale.push(format!("{} ({})", block.file, block.begin));
            }
        }
    }
    Ok(stale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_guides_variable_tables_are_the_models_tables() {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
        let stale = update(root, &crate::shipped(), false).unwrap();
        assert!(stale.is_empty(), "stale variable tables, run `make docs`: {stale:?}");
    }

    #[test]
    fn a_changed_description_makes_its_block_stale() {
        let info = &eps_fmu::models::eps_plant::INFO;
        let block = &blocks(&[info])[0];
        let text = format!("a\n{}\nold\n{}\nb\n", block.begin, block.end);
        let new = replaced(&text, block).unwrap();
        assert!(
            new.contains("| 0 | `T_ha` | input | Real | N.m | 0 |") && new.starts_with("a\n") && new.ends_with("\nb\n")
        );
        assert_eq!(replaced(&new, block).unwrap(), new);
        assert!(replaced("no markers", block).unwrap_err().contains("lacks the marker"));
    }

    #[test]
    fn every_user_variable_exists_and_a_pipe_in_a_description_is_escaped() {
        for info in crate::shipped() {
            assert!(user_table(info).lines().count() == user_variables(info).len() + 2);
        }
        let plant = &eps_fmu::models::eps_plant::INFO;
        let row = full_table(plant).lines().find(|l| l.contains("`F_stop`")).unwrap().to_string();
        assert!(row.contains("\\|x_r\\|"), "{row}");
    }
}
