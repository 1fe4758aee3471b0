//! The seat as data: what a seat TOML file holds, with the built-in default seat.
//!
//! Frame and units: mm, N, MPa, tonne/mm³, degrees for angles. The global frame has its origin at the
//! rear edge of the cushion pan's top surface on the seat centre line; x points forward (along the
//! thigh), y to the occupant's left, z up. Every field has a default, so a TOML file states only what
//! differs from the default seat (a typical mid-size car driver seat). Each default says where its
//! number comes from: [V] verified in the cited source, [D] derived from a cited data file, [U] an
//! engineering assumption to be confirmed (tags as in `shared/reference/domain-facts.md`).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// The whole seat: geometry of cushion and backrest, foams per region, cover, suspension and the
/// user's material cards.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SeatSpec {
    pub cushion: CushionSpec,
    pub backrest: BackrestSpec,
    pub foams: FoamSpec,
    pub cover: CoverSpec,
    pub suspension: SuspensionSpec,
    /// User material cards by name (`[materials.NAME]`), referred to from [`FoamSpec`].
    pub materials: BTreeMap<String, MaterialCard>,
    /// A user's own mesh instead of the parametric geometry (see [`crate::user_mesh`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub user_mesh: Option<crate::user_mesh::UserMeshSpec>,
}

/// Seat cushion. The cross-section across the seat is: lateral bolster | insert | lateral bolster.
/// Each bolster rises from the insert edge with a flank inclined at `bolster_angle` to the cushion
/// plane until it reaches `bolster_height` above the insert surface, then stays flat to the outer edge.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CushionSpec {
    /// Cushion length along the thigh, rear edge to front edge (mm). Default 440 mm ≈ the 5th
    /// percentile female buttock–popliteal length, 441 mm [D: ANSUR II female
    /// `buttockpopliteallength`], the usual upper bound so that the front edge clears the popliteal
    /// region (cushion length governs thigh support: Reed et al. 2000, thesis §2). Thesis Table 6
    /// varies it by ± 20 mm.
    pub length: f64,
    /// Overall width, bolster edge to bolster edge (mm). Default 540 = insert + 2 × 100 mm bolsters [U].
    pub width: f64,
    /// Foam thickness of the insert (pan to occupant surface, cover included) (mm). Default 90 mm:
    /// "foam under hip should be > 80 mm" at Ph = 6.2 kPa (Wang, Xing, Huang 2019, SAE 2019-01-5024) [V].
    pub thickness: f64,
    /// Seat-pan angle: cushion plane above horizontal, front up (degrees). Default 12° [U], inside the
    /// 0–15° range of the PIPER seat (Liu et al. 2023) [V].
    pub pan_angle: f64,
    /// Width of the central insert (mm). Default 340 mm [U], below the male median hip breadth sitting
    /// 378 mm [D: ANSUR II] so that the hips bear on the bolster flanks.
    pub insert_width: f64,
    /// Height of the bolster top above the insert surface (mm). Default 35 mm [U].
    pub bolster_height: f64,
    /// Inclination of the bolster flank to the cushion plane (degrees). Default 35° [U]; thesis Table 6
    /// varies it by ± 10°.
    pub bolster_angle: f64,
    /// Surface profile along the thigh: rise of the whole top surface at mid-length, a sin² bump that is
    /// zero at the rear and front edges (mm; > 0 convex, < 0 concave). Default 0; thesis Table 6 range
    /// 0..+10 mm (concave left out there for cover durability).
    pub profile_along: f64,
    /// Surface profile across: rise of the insert surface on the centre line, a cos² bump that is zero
    /// at the insert edges (mm; > 0 convex, < 0 concave). Default 0 [U].
    pub profile_across: f64,
}

impl Default for CushionSpec {
    fn default() -> Self {
        CushionSpec {
            length: 440.0,
            width: 540.0,
            thickness: 90.0,
            pan_angle: 12.0,
            insert_width: 340.0,
            bolster_height: 35.0,
            bolster_angle: 35.0,
            profile_along: 0.0,
            profile_across: 0.0,
        }
    }
}

/// Backrest. Same cross-section layout as the cushion; its bolsters rise towards the occupant.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct BackrestSpec {
    /// Height of the backrest foam along its plane (mm). Default 600 mm [U] (headrest not modelled).
    pub height: f64,
    /// Overall width (mm). Default 500 = insert + 2 × 90 mm bolsters [U].
    pub width: f64,
    /// Foam thickness of the insert, frame to occupant surface, cover included (mm). Default 70 mm [U].
    pub thickness: f64,
    /// Recline: backrest plane behind vertical (degrees). Default 22°, so that the seat-pan-to-backrest
    /// angle is 90° + 22° − 12° = 100°, the angle of the PIPER comfort seat (Liu et al. 2023) [V].
    pub recline: f64,
    /// Width of the central insert (mm). Default 320 mm ≈ the male 95th percentile chest breadth,
    /// 320 mm [D: ANSUR II `chestbreadth`].
    pub insert_width: f64,
    /// Height of the bolster top above the insert surface (mm). Default 35 mm [U].
    pub bolster_height: f64,
    /// Inclination of the bolster flank to the backrest plane (degrees). Default 35° [U]; thesis
    /// Table 6 varies it by ± 10°.
    pub bolster_angle: f64,
    /// Lumbar/surface profile: forward rise of the whole front surface at `lumbar_height` (mm; > 0
    /// convex, < 0 concave), a sin²/cos² bump zero at the bottom and top edges. Default 0; thesis
    /// Table 6 range ± 10 mm.
    pub lumbar_profile: f64,
    /// Height of the profile's apex above the backrest bottom (mm). Default 180 mm [U].
    pub lumbar_height: f64,
}

impl Default for BackrestSpec {
    fn default() -> Self {
        BackrestSpec {
            height: 600.0,
            width: 500.0,
            thickness: 70.0,
            recline: 22.0,
            insert_width: 320.0,
            bolster_height: 35.0,
            bolster_angle: 35.0,
            lumbar_profile: 0.0,
            lumbar_height: 180.0,
        }
    }
}

/// The foam of each region, by name: a foam-library ID ("ID01".."ID12", `seatlab-foam`) or a
/// `[materials]` entry. The name becomes the material name in the model. Defaults: the middle grade
/// of each application in the library (ID01–03 backrest insert, ID04–06 backrest bolster, ID07–09
/// cushion insert, ID10–12 cushion bolster; CV40 graded 2.5–9 kPa — derived, not measured foams).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct FoamSpec {
    pub cushion_insert: String,
    pub cushion_lateral: String,
    pub backrest_insert: String,
    pub backrest_lateral: String,
}

impl Default for FoamSpec {
    fn default() -> Self {
        FoamSpec {
            cushion_insert: "ID08".into(),
            cushion_lateral: "ID11".into(),
            backrest_insert: "ID02".into(),
            backrest_lateral: "ID05".into(),
        }
    }
}

/// The trim cover: one layer of hexahedra over the occupant-side surfaces, sharing its nodes with
/// the foam (the thesis merges cover and foam nodes, §3 "Seat modelling").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CoverSpec {
    /// Layer thickness, measured along the foam's thickness direction (mm). Default 2 mm [U].
    pub thickness: f64,
    /// Young's modulus (MPa). Default 3.4 MPa [D]: car seat covers carry 16.9 N at 5 % elongation
    /// (scupgkg.cn article 3731, market covers); for a 50 mm strip [U: GB/T 3923.1 strip width] that
    /// is 6.8 N/mm per unit width, i.e. E = 6.8 / 2 mm = 3.4 MPa for the 2 mm layer.
    pub youngs_modulus: f64,
    /// Poisson ratio. Default 0.3 [U].
    pub poisson: f64,
    /// Density (t/mm³). Default 2.5e-10 (≈ 0.5 kg/m² over 2 mm) [U].
    pub density: f64,
}

impl Default for CoverSpec {
    fn default() -> Self {
        CoverSpec {
            thickness: 2.0,
            youngs_modulus: 3.4,
            poisson: 0.3,
            density: 2.5e-10,
        }
    }
}

/// The suspension under the foam: a layer of linear elastic hexahedra (ν = 0) between the foam and
/// the rigid frame, whose Young's modulus E = k·t gives the areal stiffness k (pressure per
/// deflection) over the layer thickness t.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SuspensionSpec {
    /// Cushion pan/suspension areal stiffness (N/mm³ = MPa/mm). Default 0.01 [U]: about 20 × the
    /// compression stiffness E/T of the insert foam, i.e. a stiff stamped pan.
    pub cushion_stiffness: f64,
    /// Backrest suspension areal stiffness (N/mm³). Default 0.002 [U]: a wire/plastic mat, about 3 ×
    /// the backrest foam's E/T.
    pub backrest_stiffness: f64,
    /// Thickness of the suspension layer (mm). Default 10 mm.
    pub layer_thickness: f64,
}

impl Default for SuspensionSpec {
    fn default() -> Self {
        SuspensionSpec {
            cushion_stiffness: 0.01,
            backrest_stiffness: 0.002,
            layer_thickness: 10.0,
        }
    }
}

/// A user material card: `[materials.NAME] hyperfoam = { mu = [..], alpha = [..], nu = [..] }`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MaterialCard {
    pub hyperfoam: HyperfoamCard,
    /// Density (t/mm³).
    #[serde(default)]
    pub density: Option<f64>,
}

/// `*HYPERFOAM, N=n` parameters: μᵢ (MPa), αᵢ and νᵢ, one entry per term.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct HyperfoamCard {
    pub mu: Vec<f64>,
    pub alpha: Vec<f64>,
    pub nu: Vec<f64>,
}
