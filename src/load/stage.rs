//! The file's `stage`: where the renderer puts the ground, and which bones cast shadows.

use super::Problem;
use super::issues::Issues;
use super::skeleton::BoneIndex;
use crate::format::RigFile;
use crate::rig2d::{BoneId, Stage};

pub(super) fn convert_stage(file: &RigFile, index: &BoneIndex<'_>, issues: &mut Issues) -> Stage {
    let Some(st) = &file.stage else {
        return Stage::default();
    };
    if let Some(g) = st.ground {
        issues.finite("stage.ground", "ground", g);
    }
    let shadows = st.shadows.as_ref().map(|names| {
        let mut ids: Vec<BoneId> = Vec::with_capacity(names.len());
        for (i, name) in names.iter().enumerate() {
            let at = format!("stage.shadows[{i}]");
            if let Some(id) = index.lookup(name, at.clone(), issues) {
                if let Some(first) = names[..i].iter().position(|n| n == name) {
                    issues.push(
                        at,
                        Problem::DuplicateName {
                            what: "shadow bone",
                            name: name.clone(),
                            first: format!("stage.shadows[{first}]"),
                        },
                    );
                } else {
                    ids.push(id);
                }
            }
        }
        ids
    });
    Stage {
        ground: st.ground,
        shadows,
    }
}
