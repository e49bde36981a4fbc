// Vertex processing: object -> clip coordinates, per-vertex lighting (or the
// current colour), the reference's vertex colour clamp, the clip test and the
// viewport transform. Runs over a whole batch, stage by stage.
#pragma once

#include "core/derived_state.hpp"
#include "vertex/vertex_types.hpp"

namespace fgl {

void processVertices(const DerivedState& d, const RawVertex* in, int count, ProcessedVertex* out,
                     PipelineScratch& scratch, bool useSpecialised = true);

}  // namespace fgl
