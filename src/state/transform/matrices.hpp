#pragma once
// Matrix stacks and the transformation commands (GL 1.5 §2.11.2). Matrices are
// column-major as GL lays them out: m[12..14] is the translation.
#include <array>

#include "state/core/context.hpp"

namespace softgl::state {

using Matrix16 = std::array<double, 16>;

// The stack glMatrixMode selects (the texture stack of the active unit).
MatrixStack& currentMatrixStack(Context& ctx);

void matrixMode(Context& ctx, GLenum mode);
void activeTexture(Context& ctx, GLenum unit);  // selects the GL_TEXTURE stack
void loadIdentity(Context& ctx);
void loadMatrix(Context& ctx, const Matrix16& m);
void multMatrix(Context& ctx, const Matrix16& m);
void loadTransposeMatrix(Context& ctx, const Matrix16& m);
void multTransposeMatrix(Context& ctx, const Matrix16& m);
void pushMatrix(Context& ctx);
void popMatrix(Context& ctx);
void translate(Context& ctx, double x, double y, double z);
void rotate(Context& ctx, double angleDeg, double x, double y, double z);
void scale(Context& ctx, double x, double y, double z);
void frustum(Context& ctx, double l, double r, double b, double t, double n, double f);
void ortho(Context& ctx, double l, double r, double b, double t, double n, double f);

// The closed forms, for the commands above and for tests.
glm::dmat4 rotationMatrix(double angleDeg, double x, double y, double z);
glm::dmat4 frustumMatrix(double l, double r, double b, double t, double n, double f);
glm::dmat4 orthoMatrix(double l, double r, double b, double t, double n, double f);

}  // namespace softgl::state
