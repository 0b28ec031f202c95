//! `tribograph schema`: the JSON Schema (draft-07) of the model format.

use std::process::ExitCode;

use anyhow::Result;
use tribograph::schema;

/// Print the schema.
pub fn run() -> Result<ExitCode> {
    println!("{}", serde_json::to_string_pretty(&schema::model_schema())?);
    Ok(ExitCode::SUCCESS)
}
