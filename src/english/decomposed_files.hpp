// LTLMoP's files of a decomposed task, as its `decompose` step leaves them beside the task: the
// pieces map (`<stem>_decomposed.regions`, pieces named p1 .. pN) and the `.spec` with its
// `RegionMapping:` section saying which pieces each region name covers (`r1 = p12`,
// `between$r1$and$r2$ = p15`, `others = p1, p2`), so that LTLMoP's own tools read mnemo's
// decomposition.
#pragma once

#include <string>

#include "english/compile.hpp"

namespace mnemo::english {

struct DecomposedFiles {
  std::string regions;  // the _decomposed.regions text
  std::string spec;     // the .spec text with its RegionMapping section rewritten
};

// `spec_text` is the task's .spec as read (task.file.path's contents).
DecomposedFiles decomposed_files(const CompiledTask& task, const std::string& spec_text);

// `spec_text` with the body of its `RegionMapping:` section replaced by `mapping` (lines, each
// ending in a newline); when the file has none, the section is added before `Spec:` (at the end
// when there is no `Spec:` either). The rest of the text is kept byte for byte, line ends included.
std::string with_region_mapping(const std::string& spec_text, const std::string& mapping);

}  // namespace mnemo::english
