// Vertex processing: object -> clip coordinates, per-vertex lighting (or the
// current colour), the reference's vertex colour clamp, the clip test and the
// viewport transform. Runs over a whole batch, stage by stage.
#pragma once

#include "core/derived_state.hpp"
#include "vertex/vertex_types.hpp"

namespace fgl {

// Which vertex attributes the batch really varies (the reference's vertex
// format); an attribute that does not vary is read from the current value.
struct BatchInputs {
  bool colorVaries = true;
  const float* currentColor = nullptr;           // used when !colorVaries
  const float* currentSecondaryColor = nullptr;  // likewise
  // Unlit and constant: colours reach the fragment stage uninterpolated and unclamped.
  bool constantColors(const DerivedState& d) const { return !d.lighting && !colorVaries; }
};

void processVertices(const DerivedState& d, const BatchInputs& inputs, const RawVertex* in, int count,
                     ProcessedVertex* out, PipelineScratch& scratch, bool useSpecialised = true);

// The fog coordinate of each vertex, as the reference's vertex program computes it.
void computeFogCoordinates(const DerivedState& d, const RawVertex* in, int count, ProcessedVertex* out);

}  // namespace fgl
