//! Snapshots of draws that have run, kept for the next state changes. A program of many
//! small draws changes a material or a matrix before nearly every one, so each draw has a
//! snapshot of its own; once its draw has run, a snapshot no one else holds is rebuilt in
//! place for a later draw (`DrawSnapshot::rebuild`) instead of being freed while a new one
//! is allocated — with its lighting state and set-up, that was eight allocations a draw.

use std::sync::Arc;

use crate::lighting::LitState;

use super::draw::DrawSnapshot;

/// At most this many of each are kept: a run of deferred draws holds one snapshot a draw at
/// most, so this covers the runs of small draws without keeping the memory of a huge one.
pub const KEEP: usize = 4096;

#[derive(Default)]
pub struct SnapshotPool {
    snapshots: Vec<Arc<DrawSnapshot>>,
    /// Lighting states a reused snapshot let go of (some may still be shared: checked when
    /// one is taken).
    lighting: Vec<Arc<LitState>>,
}

impl SnapshotPool {
    /// The snapshot of a draw that has run: kept if nothing else holds it (the textures it
    /// samples are let go at once).
    pub fn keep(&mut self, mut snapshot: Arc<DrawSnapshot>) {
        if self.snapshots.len() < KEEP {
            if let Some(s) = Arc::get_mut(&mut snapshot) {
                s.texture = None;
                self.snapshots.push(snapshot);
            }
        }
    }

    /// A kept snapshot, for `DrawSnapshot::rebuild` (no one else holds it).
    pub fn take(&mut self) -> Option<Arc<DrawSnapshot>> {
        self.snapshots.pop()
    }

    pub fn keep_lighting(&mut self, lighting: Arc<LitState>) {
        if self.lighting.len() < KEEP {
            self.lighting.push(lighting);
        }
    }

    /// A kept lighting state no one else holds any more.
    pub fn take_lighting(&mut self) -> Option<Arc<LitState>> {
        while let Some(mut l) = self.lighting.pop() {
            if Arc::get_mut(&mut l).is_some() {
                return Some(l);
            }
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use glam::{Vec3, Vec4};

    use crate::lighting::params::MaterialParam;
    use crate::lighting::LightingState;
    use crate::pipeline::draw::SnapshotInputs;
    use crate::pipeline::path::DrawPath;
    use crate::quality::Quality;
    use crate::raster::clip::UserPlanes;
    use crate::state::enums::{Face, PrimitiveMode};
    use crate::state::{FragmentState, RasterState, TransformState};
    use crate::texture::TextureState;

    #[test]
    fn a_state_change_after_a_run_reuses_a_snapshot_of_a_run_draw() {
        let (transform, texture) = (TransformState::default(), TextureState::default());
        let mut lighting = LightingState::default();
        lighting.enabled = true;
        lighting.set_light_enabled(0, true);
        let mut path = DrawPath::default();
        let draw = |path: &mut DrawPath, lighting: &LightingState| {
            let inputs = SnapshotInputs {
                transform: &transform,
                quality: Quality::Exact,
                lighting,
                raster: RasterState::default(),
                fragment: FragmentState::default(),
                clip_planes: UserPlanes::default(),
                depth_bits: 24,
                texture: &texture,
            };
            let snapshot = path.snapshot(&inputs);
            path.begin(false);
            for x in [0.0, 1.0, 0.0] {
                let p = Vec4::new(x, x * 0.5, 0.0, 1.0);
                path.batch.push(p, Vec3::Z, Vec4::ONE, true);
            }
            path.submit(PrimitiveMode::Triangles, Arc::clone(&snapshot), None);
            snapshot
        };
        // Ten draws, each after a material change: ten snapshots, all held until the run.
        let mut first = Vec::new();
        for i in 0..10 {
            let d = Vec4::new(0.1 * i as f32, 0.5, 0.5, 1.0);
            lighting
                .set_material(Face::Front, MaterialParam::Diffuse(d))
                .unwrap();
            first.push(Arc::as_ptr(&draw(&mut path, &lighting)));
        }
        path.run_deferred();
        // The next changes take the snapshots of the nine run draws not still the last one.
        for i in 0..9 {
            let d = Vec4::new(0.5, 0.1 * i as f32, 0.5, 1.0);
            lighting
                .set_material(Face::Front, MaterialParam::Diffuse(d))
                .unwrap();
            let again = draw(&mut path, &lighting);
            assert!(
                first[..9].contains(&Arc::as_ptr(&again)),
                "draw {i}: a new snapshot"
            );
            let front = again.lighting.setup().materials[0];
            assert_eq!(front.diffuse, d, "rebuilt for the new material");
        }
    }
}
