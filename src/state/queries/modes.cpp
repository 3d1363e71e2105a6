// glGet of render mode, selection, feedback, evaluator grids and the
// attribute stacks (GL 1.5 tables 6.22, 6.31, 6.32, 6.33).
#include "state/queries/value.hpp"

namespace softgl::state {

QueryResult queryModes(Context& ctx, GLenum pname) {
  const SelectFeedbackState& s = ctx.selectFeedback;
  const EvalAttribs& e = ctx.evaluators.attribs;
  switch (pname) {
    case GL_RENDER_MODE:
      return integer(s.renderMode);
    case GL_NAME_STACK_DEPTH:
      return integer(s.nameDepth);
    case GL_MAX_NAME_STACK_DEPTH:
      return integer(kMaxNameStackDepth);
    case GL_SELECTION_BUFFER_SIZE:
      return integer(s.selectSizeAsGiven);
    case GL_FEEDBACK_BUFFER_SIZE:
      return integer(double(s.feedback.size));
    case GL_FEEDBACK_BUFFER_TYPE:
      return integer(s.feedback.glType);
    case GL_MAX_EVAL_ORDER:
      return integer(kMaxEvalOrder);
    case GL_MAP1_GRID_DOMAIN:
      return makeValue(QueryKind::Float, {e.grid1u1, e.grid1u2});
    case GL_MAP1_GRID_SEGMENTS:
      return integer(e.grid1n);
    case GL_MAP2_GRID_DOMAIN:
      return makeValue(QueryKind::Float, {e.grid2u1, e.grid2u2, e.grid2v1, e.grid2v2});
    case GL_MAP2_GRID_SEGMENTS:
      return makeValue(QueryKind::Integer, {double(e.grid2un), double(e.grid2vn)});
    case GL_ATTRIB_STACK_DEPTH:
      return integer(double(ctx.attribStack.size()));
    case GL_CLIENT_ATTRIB_STACK_DEPTH:
      return integer(double(ctx.clientAttribStack.size()));
    case GL_MAX_CLIENT_ATTRIB_STACK_DEPTH:
      return integer(kMaxClientAttribStackDepth);
    default:
      return std::nullopt;
  }
}

}  // namespace softgl::state
