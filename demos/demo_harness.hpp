#pragma once
// What the demos share: command line, an OSMesa context drawing into a user
// RGBA buffer with a 24-bit depth buffer, and writing the result.
#include <GL/osmesa.h>

#include <string>
#include <vector>

struct DemoOptions {
  std::string out;
  int width = 512;
  int height = 512;
  double angle = 0.0;  // degrees; each demo says what it turns
};

// Parses [--out FILE] [--size WxH] [--angle A]; prints usage and returns false on a bad line.
bool parseDemoOptions(int argc, char** argv, const char* defaultOut, DemoOptions* options);

struct OffscreenTarget {
  OSMesaContext context = nullptr;
  std::vector<unsigned char> pixels;  // RGBA, bottom row first
  int width = 0;
  int height = 0;
  double startSeconds = 0.0;  // when drawing began, for the summary
};

// Creates an RGBA context with depth bits and makes it current on the buffer.
bool openOffscreen(int width, int height, OffscreenTarget* target);

// parseDemoOptions, then openOffscreen at the requested size; starts the clock.
bool startDemo(int argc, char** argv, const char* defaultOut, DemoOptions* options,
               OffscreenTarget* target);

// glFinish, writes the PNG, prints the one-line summary, destroys the context.
// Returns the process exit code.
int finishDemo(const char* name, const DemoOptions& options, OffscreenTarget* target);
