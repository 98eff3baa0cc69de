//! glEnable / glDisable / glIsEnabled over the capabilities softgl implements.

use crate::context::Context;
use crate::state::enums::Capability;

impl Context {
    pub fn set_capability(&mut self, cap: Capability, on: bool) {
        match cap {
            Capability::CullFace => self.raster.cull_enabled = on,
            Capability::DepthTest => self.fragment.depth_test = on,
            Capability::Blend => self.fragment.blend = on,
            Capability::ScissorTest => self.fragment.scissor_test = on,
            Capability::AlphaTest => self.fragment.alpha_test = on,
            Capability::Dither => self.fragment.dither = on,
            Capability::ColorSum => self.fragment.color_sum = on,
            Capability::Lighting => self.lighting.enabled = on,
            Capability::Light(i) => self.lighting.set_light_enabled(i, on),
            Capability::Normalize => self.transform.normalize = on,
            Capability::RescaleNormal => self.transform.rescale_normal = on,
            Capability::ColorMaterial => {
                let color = self.current.color;
                self.lighting.set_color_material_enabled(on, color);
            }
            Capability::PolygonOffsetFill => self.raster.offset_fill = on,
            Capability::PolygonOffsetLine => self.raster.offset_line = on,
            Capability::PolygonOffsetPoint => self.raster.offset_point = on,
            Capability::PointSmooth => self.raster.point_smooth = on,
            Capability::LineSmooth => self.raster.line_smooth = on,
            Capability::PolygonSmooth => self.raster.polygon_smooth = on,
            Capability::Fog => self.fragment.fog.enabled = on,
            Capability::LineStipple => self.misc.line_stipple = on,
            Capability::PolygonStipple => self.misc.polygon_stipple = on,
            Capability::ClipPlane(i) => self.misc.clip_enabled[i] = on,
            Capability::Texture(t) => self.texture.active_unit_mut().enabled[t.index()] = on,
            Capability::TexGen(i) => self.texture.active_unit_mut().gen[i].enabled = on,
            Capability::StencilTest => self.fragment.stencil.test = on,
            Capability::ColorLogicOp => self.fragment.color_logic_op = on,
            Capability::IndexLogicOp => self.fragment.index_logic_op = on,
            Capability::Map1(k) => self.eval.settings.set_enabled(k, 1, on),
            Capability::Map2(k) => self.eval.settings.set_enabled(k, 2, on),
            Capability::AutoNormal => self.eval.settings.auto_normal = on,
            Capability::Multisample => self.misc.multisample.enabled = on,
            Capability::SampleAlphaToCoverage => self.misc.multisample.alpha_to_coverage = on,
            Capability::SampleAlphaToOne => self.misc.multisample.alpha_to_one = on,
            Capability::SampleCoverage => self.misc.multisample.coverage = on,
        }
    }

    pub fn is_enabled(&self, cap: Capability) -> bool {
        match cap {
            Capability::CullFace => self.raster.cull_enabled,
            Capability::DepthTest => self.fragment.depth_test,
            Capability::Blend => self.fragment.blend,
            Capability::ScissorTest => self.fragment.scissor_test,
            Capability::AlphaTest => self.fragment.alpha_test,
            Capability::Dither => self.fragment.dither,
            Capability::ColorSum => self.fragment.color_sum,
            Capability::Lighting => self.lighting.enabled,
            Capability::Light(i) => self.lighting.light_enabled(i),
            Capability::Normalize => self.transform.normalize,
            Capability::RescaleNormal => self.transform.rescale_normal,
            Capability::ColorMaterial => self.lighting.color_material_enabled(),
            Capability::PolygonOffsetFill => self.raster.offset_fill,
            Capability::PolygonOffsetLine => self.raster.offset_line,
            Capability::PolygonOffsetPoint => self.raster.offset_point,
            Capability::PointSmooth => self.raster.point_smooth,
            Capability::LineSmooth => self.raster.line_smooth,
            Capability::PolygonSmooth => self.raster.polygon_smooth,
            Capability::Fog => self.fragment.fog.enabled,
            Capability::LineStipple => self.misc.line_stipple,
            Capability::PolygonStipple => self.misc.polygon_stipple,
            Capability::ClipPlane(i) => self.misc.clip_enabled[i],
            Capability::Texture(t) => self.texture.active_unit().enabled[t.index()],
            Capability::TexGen(i) => self.texture.active_unit().gen[i].enabled,
            Capability::StencilTest => self.fragment.stencil.test,
            Capability::ColorLogicOp => self.fragment.color_logic_op,
            Capability::IndexLogicOp => self.fragment.index_logic_op,
            Capability::Map1(k) => self.eval.settings.enabled(k, 1),
            Capability::Map2(k) => self.eval.settings.enabled(k, 2),
            Capability::AutoNormal => self.eval.settings.auto_normal,
            Capability::Multisample => self.misc.multisample.enabled,
            Capability::SampleAlphaToCoverage => self.misc.multisample.alpha_to_coverage,
            Capability::SampleAlphaToOne => self.misc.multisample.alpha_to_one,
            Capability::SampleCoverage => self.misc.multisample.coverage,
        }
    }
}
