#pragma once
// How an entry point reaches the context. Entry points hold no logic: they
// fetch the calling thread's context and forward to a state function
// `void f(state::Context&, Args...)`.
//
// - listed<F>(args...): a command that display lists record (GL 1.5 §5.4).
//   While a list is compiled it is appended as a closure over copies of the
//   arguments (the caller turns pointer arguments into values first), and
//   executed as well under GL_COMPILE_AND_EXECUTE. glBegin, glEnd and what may come
//   between them also go to the list's run recorder (state/lists/list_compile.hpp).
// - immediate<F>(args...): a command that is never compiled (queries,
//   client state, list management); it runs at once and may return a value.
#include <type_traits>
#include <utility>

#include "state/core/context.hpp"
#include "state/lists/list_compile.hpp"

namespace softgl::api {

// Appends the command to the list being compiled; true when it also runs
// (GL_COMPILE_AND_EXECUTE). Out of line, so that the immediate path of every
// entry point (glVertex, glNormal, ...) stays a test and a tail call.
template <auto F, typename... Args>
[[gnu::noinline, gnu::cold]] bool compileCommand(state::Context& ctx, Args... args) {
  ctx.lists.pending.commands.emplace_back([=](state::Context& c) { F(c, args...); });
  state::noteRecorded<F>(ctx.lists, args...);
  return ctx.lists.compileMode == GL_COMPILE_AND_EXECUTE;
}

template <auto F, typename... Args>
inline void listed(Args... args) {
  state::Context* ctx = state::currentContext();
  if (!ctx) return;
  if (ctx->lists.compiling && !compileCommand<F>(*ctx, args...)) return;
  F(*ctx, args...);
}

template <auto F, typename... Args>
inline auto immediate(Args&&... args) {
  state::Context* ctx = state::currentContext();
  using Result = decltype(F(*ctx, std::forward<Args>(args)...));
  if (!ctx) {
    if constexpr (std::is_void_v<Result>) {
      return;
    } else {
      return Result{};
    }
  }
  return F(*ctx, std::forward<Args>(args)...);
}

}  // namespace softgl::api
