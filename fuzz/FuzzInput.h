// What both harnesses do first: the input bytes into a temporary file of this process (the
// loaders read files, as users' programs do).
#ifndef RAPTOR_FUZZ_FUZZ_INPUT_H
#define RAPTOR_FUZZ_FUZZ_INPUT_H

#include <unistd.h>

#include <cstdint>
#include <fstream>
#include <string>

/// Writes data to /tmp/raptor_fuzz_<pid><suffix> and returns the path.
inline const std::string& write_fuzz_input(const uint8_t* data, size_t size, const char* suffix) {
    static const std::string path =
        "/tmp/raptor_fuzz_" + std::to_string(static_cast<long>(getpid())) + suffix;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path;
}

#endif
