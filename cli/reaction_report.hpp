#pragma once
// Reports of the joint reactions (loads/joint_reactions.hpp) of a solved posture.
#include <string>

#include "json_writer.hpp"
#include "sinew/loads/joint_reactions.hpp"
#include "sinew/model/model.hpp"

namespace sinew::cli {

// `contact`: the thorax's push on the scapula when the girdle is in equilibrium, or null.
std::string reactions_table(const Model& model, const JointReactions& reactions, const ThoraxContact* contact);
// Key `joint_reactions`: one object per joint; `thorax_contact`: one per guide point, with a
// contact (docs/joint_loads.md).
void reactions_json(JsonWriter& json, const Model& model, const JointReactions& reactions,
                    const ThoraxContact* contact);

}  // namespace sinew::cli
