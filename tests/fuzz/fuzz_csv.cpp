// CSV in any dialect (core/csv): the table and every column as numbers.
#include "core/csv.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  skjump::fuzz::ExpectAcceptedOrInputError([&] {
    const skjump::CsvTable table = skjump::CsvTable::Parse(text, "fuzz.csv");
    for (const std::string& column : table.header()) table.Numbers(column);
  });
  return 0;
}
