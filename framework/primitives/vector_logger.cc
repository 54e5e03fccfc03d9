#include "rled/framework/primitives/vector_logger.h"

#include <stdexcept>
#include <utility>

#include "rled/framework/diagram.h"
#include "rled/framework/primitives/primitive_checks.h"

namespace rled {


namespace {

// The context of `system` inside `context`, a context of `diagram`, where `diagram` is
// an ancestor of `system` (walks up to it, then descends through the subcontexts).
const Context& DescendTo(const System& system, const Diagram& diagram, const Context& context) {
  const Diagram* parent = system.get_parent();
  if (parent == &diagram) return diagram.GetSubsystemContext(system, context);
  return parent->GetSubsystemContext(system, DescendTo(*parent, diagram, context));
}

// VectorLog checks the names; its message gets the block's name in front.
VectorLog InitialLog(const std::string& block, int size, std::vector<std::string> column_names) {
  try {
    return VectorLog(size, std::move(column_names));
  } catch (const std::invalid_argument& e) {
    ThrowInvalidArgument("VectorLogger", block, e.what());
  }
}

}  // namespace

VectorLogger::VectorLogger(std::string name, int size, double period, std::vector<std::string> column_names)
    : LeafSystem(std::move(name)), period_(period) {
  CheckSize("VectorLogger", get_name(), "size", size);
  CheckFinite("VectorLogger", get_name(), "period", period);
  if (period < 0)
    ThrowInvalidArgument("VectorLogger", get_name(), "period = " + FormatNumber(period) + " must be >= 0");
  u_ = &DeclarePublishOnlyInputPort("u", size);  // read only by Log()
  record_ = DeclareRecord(InitialLog(get_name(), size, std::move(column_names)));
  if (period > 0) {
    DeclarePeriodicPublish(period, 0.0, &VectorLogger::Log);
  } else {
    DeclarePerStepPublish(&VectorLogger::Log);
  }
}

void VectorLogger::Log(const Context& context) const {
  // Records are writable through a const context: publishing observes, never changes,
  // state, but a logger's samples are exactly what it is for.
  context.get_mutable_record<VectorLog>(record_).Append(context.get_time(), u_->Eval(context));
}

const VectorLog& VectorLogger::GetLog(const Context& logger_context) const {
  ValidateContext(logger_context);
  return logger_context.get_record<VectorLog>(record_);
}

VectorLog& VectorLogger::GetMutableLog(Context* logger_context) const {
  ValidateContext(*logger_context);
  return logger_context->get_mutable_record<VectorLog>(record_);
}

const Context& VectorLogger::FindContext(const Diagram& diagram, const Context& diagram_context) const {
  diagram.ValidateContext(diagram_context);
  const System* ancestor = get_parent();
  while (ancestor != nullptr && ancestor != &diagram) ancestor = ancestor->get_parent();
  if (ancestor == nullptr)
    ThrowInvalidArgument("VectorLogger", get_name(),
                     "FindLog: '" + GetPath() + "' is not inside diagram '" + diagram.GetPath() + "'");
  return DescendTo(*this, diagram, diagram_context);
}

const VectorLog& VectorLogger::FindLog(const Diagram& diagram, const Context& diagram_context) const {
  return GetLog(FindContext(diagram, diagram_context));
}

VectorLog& VectorLogger::FindMutableLog(const Diagram& diagram, Context* diagram_context) const {
  // Records are mutable through a const context (see Log); the pointer only says so.
  return FindContext(diagram, *diagram_context).get_mutable_record<VectorLog>(record_);
}

}  // namespace rled
