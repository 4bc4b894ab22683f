#pragma once
// The rows of the key table as written (key_table_data.cpp); key_table.cpp turns them into
// KeySpecs. One row:
//   path     JSON path pattern ("*": any array index or map key; "**": the rest of the
//            path, for a map key that holds '/'; quantities without unit)
//   type     "number", "integer", "boolean", "string", "choice:a|b|c", "quantity:<dimension>",
//            "quantity3:<dimension>", "quantity_array:<dimension>", "number_array",
//            "string_array", "object", "object_array", "map", "any" ("any:number|object":
//            the JSON types allowed); a trailing "+" (e.g. "quantity:angle+"): one value or an
//            array of them
//   need     "required", "" (optional, no default) or the default ("0.5", "\"rk4\"", ...)
//   domain   "" or ">= 0", "> 0", "<= 1", "[0, 1]", "(0, 1]", "[-30, 30] deg" (a unit
//            suffix converts the bounds to SI)
//   text     one line
#include <string>
#include <vector>

namespace freerun::key_rows {

struct Row {
  std::string path;
  std::string type;
  const char* need;
  const char* domain;
  const char* text;
};

struct Kind {
  const char* kind;
  const char* text;
  std::vector<Row> rows;
};

const std::vector<Kind>& rows();

}  // namespace freerun::key_rows
