//! Design variables: setting any seat field by its dotted TOML name, and the design box of the
//! thesis' study (Table 6), for DOE and optimisation drivers.

use crate::SeatError;
use crate::spec::SeatSpec;

/// One continuous design variable with its range.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Variable {
    /// Dotted field name, as in the TOML (`cushion.length`).
    pub name: String,
    pub lower: f64,
    pub upper: f64,
}

impl SeatSpec {
    /// The seat with the field `path` (dotted TOML name, e.g. `cushion.bolster_angle` or
    /// `foams.cushion_insert`) set to `value`, checked against the limits.
    pub fn with(&self, path: &str, value: impl Into<toml::Value>) -> Result<SeatSpec, SeatError> {
        let unknown = || SeatError::Toml {
            file: "<design variable>".into(),
            line: 1,
            message: format!("unknown seat field '{path}'"),
        };
        let mut root = toml::Value::try_from(self).map_err(|_| unknown())?;
        let mut node = &mut root;
        for part in path.split('.') {
            node = node.get_mut(part).ok_or_else(unknown)?;
        }
        *node = match (&*node, value.into()) {
            (toml::Value::Float(_), toml::Value::Integer(i)) => toml::Value::Float(i as f64),
            (_, v) => v,
        };
        let spec: SeatSpec = root
            .try_into()
            .map_err(|e: toml::de::Error| SeatError::Toml {
                file: "<design variable>".into(),
                line: 1,
                message: format!("{path}: {}", e.message()),
            })?;
        crate::limits::check(&spec)?;
        Ok(spec)
    }

    /// The shape variables of the thesis' DOE (Table 6, §5) around this seat's values: cushion length
    /// ± 20 mm, bolster angles ± 10°, backrest profile ± 10 mm, cushion profile along the thigh
    /// 0..+10 mm (the thesis leaves the concave cushion out), and the cushion profile across ± 10 mm.
    pub fn design_box(&self) -> Vec<Variable> {
        let (cu, br) = (&self.cushion, &self.backrest);
        let v = |name: &str, lower, upper| Variable {
            name: name.into(),
            lower,
            upper,
        };
        vec![
            v("cushion.length", cu.length - 20.0, cu.length + 20.0),
            v(
                "cushion.profile_along",
                cu.profile_along,
                cu.profile_along + 10.0,
            ),
            v(
                "cushion.profile_across",
                cu.profile_across - 10.0,
                cu.profile_across + 10.0,
            ),
            v(
                "cushion.bolster_angle",
                cu.bolster_angle - 10.0,
                cu.bolster_angle + 10.0,
            ),
            v(
                "backrest.lumbar_profile",
                br.lumbar_profile - 10.0,
                br.lumbar_profile + 10.0,
            ),
            v(
                "backrest.bolster_angle",
                br.bolster_angle - 10.0,
                br.bolster_angle + 10.0,
            ),
        ]
    }

    /// The numeric value of field `path`, if it is a number.
    pub fn get(&self, path: &str) -> Option<f64> {
        let root = toml::Value::try_from(self).ok()?;
        let mut node = &root;
        for part in path.split('.') {
            node = node.get(part)?;
        }
        node.as_float()
            .or_else(|| node.as_integer().map(|i| i as f64))
    }
}
