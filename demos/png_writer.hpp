#pragma once
// Writes an RGBA8 image to a PNG file with libpng.

// `pixels` holds height rows of width RGBA bytes, bottom row first (as GL
// stores a colour buffer); the file gets the top row first. Returns false and
// prints the reason on failure.
bool writePngRgba(const char* path, int width, int height, const unsigned char* pixels);
