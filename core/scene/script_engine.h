// How the scene evaluates Tcl without knowing Tcl: tcl/ implements this interface.
// The parser keeps dynamic values `{ ... }` and macros `%{ ... }%` as source text; the
// scene registers each script once (the engine caches its compiled form) and asks for
// its value every frame.
#pragma once

#include <string>

namespace slv::scene {

class ScriptEngine {
 public:
  virtual ~ScriptEngine() = default;
  // Registers a script; returns a handle for evaluate(). Called once per script.
  virtual int compile(const std::string& script) = 0;
  // Evaluates a registered script at global scope. On failure returns false and puts
  // the Tcl error message in *error.
  virtual bool evaluate(int handle, std::string* result, std::string* error) = 0;
  // Bracket one pass over many scripts (a frame's dynamic values), so that an engine
  // sets up per-pass state once instead of per script (the Tcl engine's time limit).
  virtual void begin_pass() {}
  virtual void end_pass() {}
};

// begin_pass() / end_pass() for a scope.
class ScriptPass {
 public:
  explicit ScriptPass(ScriptEngine& e) : e_(e) { e_.begin_pass(); }
  ~ScriptPass() { e_.end_pass(); }
  ScriptPass(const ScriptPass&) = delete;
  ScriptPass& operator=(const ScriptPass&) = delete;

 private:
  ScriptEngine& e_;
};

}  // namespace slv::scene
