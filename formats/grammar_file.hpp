// Grammar files (handgrid-grammar/1, docs/recognition.md): per hand its action vocabulary and
// the chains whose actions may only follow in order. Model files embed the same block.
#pragma once

#include "algorithms/recognition/grammar.hpp"
#include "formats/yaml_fields.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

namespace handgrid::formats {

recognition::Grammar read_grammar(const std::filesystem::path& file);

// The `left:`/`right:` mapping of a grammar file's `hands:` (or a model file's `grammar:`).
recognition::Grammar parse_grammar_hands(const YamlMap& hands);
void emit_grammar_hands(YAML::Emitter& out, const recognition::Grammar& grammar);

}  // namespace handgrid::formats
