#pragma once
// Writes an RGB image as a PNG file (drive --screenshot). Uncompressed deflate blocks: no zlib
// needed, and any PNG reader takes it; a 1280x720 shot is 2.7 MB.
#include <string>
#include <vector>

namespace gs::drive {

// rgb: width*height*3 bytes, rows top-down. Throws InputError(path) when it cannot create the
// file, OutputError when it cannot write it whole.
void writePng(const std::string& path, const std::vector<unsigned char>& rgb, int width, int height);

}  // namespace gs::drive
