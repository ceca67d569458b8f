#include "hpomdp/framework/vector_log_sink.h"

#include "hpomdp/framework/diagram_builder.h"

namespace hpomdp {

VectorLogSink::VectorLogSink(int size, double period) {
  DeclareVectorInputPort("data", size);
  log_index_ = DeclareCacheEntry(VectorLog{});
  if (period > 0) {
    DeclarePeriodicPublishEvent(period, 0.0, &VectorLogSink::Record);
  } else {
    // The Simulator runs per-step publishes at initialization too.
    DeclarePerStepPublishEvent(&VectorLogSink::Record);
  }
}

const VectorLog& VectorLogSink::GetLog(const Context& context) const {
  return GetMutableLog(context);
}

VectorLog& VectorLogSink::GetMutableLog(const Context& context) const {
  return get_mutable_cache_value<VectorLog>(context, log_index_);
}

EventStatus VectorLogSink::Record(const Context& context) const {
  VectorLog& log = GetMutableLog(context);
  log.times.push_back(context.get_time());
  log.values.push_back(get_input_port().Eval(context));
  return EventStatus::Succeeded();
}

VectorLogSink* LogVectorOutput(const OutputPort& port, DiagramBuilder* builder, double period) {
  auto* sink = builder->AddSystem(std::make_unique<VectorLogSink>(port.size(), period));
  builder->Connect(port, sink->get_input_port());
  return sink;
}

}  // namespace hpomdp
