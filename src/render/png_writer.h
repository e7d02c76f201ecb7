// PNG stills through cairo (`--snapshot T:FILE.png`), written whole or not at all (OutputFile).
#pragma once

#include <filesystem>

#include "render/image.h"

namespace autopath::render {

// Writes `image` as an 8-bit RGB PNG at `path`. Throws InputError (key "snapshot") if the folder is
// missing, std::runtime_error if cairo fails to write.
void WritePng(const Image& image, const std::filesystem::path& path);

}  // namespace autopath::render
