// libFuzzer target: the Social GAN model file reader (ParseJson and the
// checks of LoadSganModelFile, predictors/README.md) on arbitrary text.
// Bad input must end in an InputError.
#include <cstddef>
#include <cstdint>
#include <string>

#include "framework/input_error.h"
#include "predictors/json_reader.h"
#include "predictors/sgan_model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    mpteb::ReadSganModelFile(mpteb::ParseJson(text, "fuzz.json"), "fuzz.json");
  } catch (const mpteb::InputError&) {
  }
  return 0;
}
