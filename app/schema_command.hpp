#pragma once
// `vesph schema scene|study`: the JSON Schema of scene or study files, generated from the
// key tables the parsers read through.
#include <string>

namespace vesph::cli {

// Prints the schema, or writes it to `out` (atomically) when given; 0 on success.
int print_schema(const std::string& which, const std::string& out);

}  // namespace vesph::cli
