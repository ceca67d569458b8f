#pragma once

#include <Eigen/Dense>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "hpomdp/framework/event.h"
#include "hpomdp/framework/system.h"
#include "hpomdp/framework/witness_function.h"

namespace hpomdp {

/// A system with no subsystems. A leaf declares in its constructor its ports,
/// state, parameters and events, and computes outputs, derivatives and
/// updates from a Context; it keeps no mutable state of its own.
class LeafSystem : public System {
 public:
  ~LeafSystem() override;

  std::unique_ptr<Context> CreateDefaultContext() const final;
  bool HasDirectFeedthrough(int input, int output) const final;

  int num_continuous_states() const { return static_cast<int>(default_continuous_.size()); }
  int num_discrete_state_groups() const { return static_cast<int>(default_discrete_.size()); }
  int num_abstract_states() const { return default_abstract_.size(); }

  /// dx/dt of the continuous state, written into `derivatives` (sized here).
  void CalcTimeDerivatives(const Context& context, Eigen::VectorXd* derivatives) const;

  /// The witness functions active in `context` (may depend on the mode).
  void GetWitnessFunctions(const Context& context,
                           std::vector<const WitnessFunction*>* witnesses) const;

  /// Declared events, for the Simulator.
  const std::vector<Event>& events() const { return events_; }

  /// Resets the state in `context` to this system's defaults.
  void SetDefaultState(Context* context) const;

 protected:
  LeafSystem() = default;

  // ---- state and parameters ----
  void DeclareContinuousState(const Eigen::VectorXd& initial);
  void DeclareContinuousState(int size) { DeclareContinuousState(Eigen::VectorXd::Zero(size)); }
  /// Returns the group index.
  int DeclareDiscreteState(const Eigen::VectorXd& initial);
  int DeclareDiscreteState(int size) { return DeclareDiscreteState(Eigen::VectorXd::Zero(size)); }
  /// Returns the abstract state index.
  template <typename T>
  int DeclareAbstractState(const T& initial) {
    default_abstract_.Add(std::make_unique<Value<T>>(initial));
    return default_abstract_.size() - 1;
  }
  int DeclareNumericParameter(const Eigen::VectorXd& value);
  template <typename T>
  int DeclareAbstractParameter(const T& value) {
    default_abstract_parameters_.Add(std::make_unique<Value<T>>(value));
    return default_abstract_parameters_.size() - 1;
  }
  /// A per-context scratch value the system may write from const methods (a
  /// log, a workspace). Returns its index for get_mutable_cache_value().
  template <typename T>
  int DeclareCacheEntry(const T& model) {
    cache_models_.push_back(std::make_unique<Value<T>>(model));
    return static_cast<int>(cache_models_.size()) - 1;
  }
  template <typename T>
  T& get_mutable_cache_value(const Context& context, int index) const {
    return MutableCacheSlotValue(context, index).get_mutable_value<T>();
  }

  // ---- ports ----
  const InputPort& DeclareVectorInputPort(std::string name, int size);
  template <typename T>
  const InputPort& DeclareAbstractInputPort(std::string name, const T& model) {
    return AddInputPort(std::move(name), PortDataType::kAbstract, 0,
                        std::make_unique<Value<T>>(model));
  }
  /// `calc(context, &value)`; `prerequisites` says what the value depends on
  /// (a bitwise or of DependencyTicket); anything without kInputsTicket has no
  /// direct feedthrough.
  template <class MySystem>
  const OutputPort& DeclareVectorOutputPort(std::string name, int size,
                                            void (MySystem::*calc)(const Context&, Eigen::VectorXd*)
                                                const,
                                            unsigned prerequisites = kAllSourcesTicket) {
    const MySystem* self = static_cast<const MySystem*>(this);
    return AddVectorOutput(
        std::move(name), size,
        [self, calc](const Context& c, AbstractValue* v) {
          (self->*calc)(c, &v->get_mutable_value<Eigen::VectorXd>());
        },
        prerequisites);
  }
  template <class MySystem, typename T>
  const OutputPort& DeclareAbstractOutputPort(std::string name, const T& model,
                                              void (MySystem::*calc)(const Context&, T*) const,
                                              unsigned prerequisites = kAllSourcesTicket) {
    const MySystem* self = static_cast<const MySystem*>(this);
    return AddOutput(
        std::move(name), PortDataType::kAbstract, 0, std::make_unique<Value<T>>(model),
        [self, calc](const Context& c, AbstractValue* v) {
          (self->*calc)(c, &v->get_mutable_value<T>());
        },
        prerequisites);
  }

  // ---- events ----
  template <class MySystem>
  void DeclarePeriodicDiscreteUpdateEvent(double period, double offset,
                                          EventStatus (MySystem::*update)(const Context&,
                                                                          DiscreteValues*) const) {
    AddPeriodic(period, offset, DiscreteEvent(update));
  }
  template <class MySystem>
  void DeclarePeriodicUnrestrictedUpdateEvent(double period, double offset,
                                              EventStatus (MySystem::*update)(const Context&,
                                                                              State*) const) {
    AddPeriodic(period, offset, UnrestrictedEvent(update));
  }
  template <class MySystem>
  void DeclarePeriodicPublishEvent(double period, double offset,
                                   EventStatus (MySystem::*publish)(const Context&) const) {
    AddPeriodic(period, offset, PublishEvent(publish));
  }
  template <class MySystem>
  void DeclarePerStepPublishEvent(EventStatus (MySystem::*publish)(const Context&) const) {
    AddTriggered(TriggerType::kPerStep, PublishEvent(publish));
  }
  template <class MySystem>
  void DeclarePerStepDiscreteUpdateEvent(EventStatus (MySystem::*update)(const Context&,
                                                                         DiscreteValues*) const) {
    AddTriggered(TriggerType::kPerStep, DiscreteEvent(update));
  }
  template <class MySystem>
  void DeclarePerStepUnrestrictedUpdateEvent(EventStatus (MySystem::*update)(const Context&, State*)
                                                 const) {
    AddTriggered(TriggerType::kPerStep, UnrestrictedEvent(update));
  }
  template <class MySystem>
  void DeclareInitializationPublishEvent(EventStatus (MySystem::*publish)(const Context&) const) {
    AddTriggered(TriggerType::kInitialization, PublishEvent(publish));
  }
  template <class MySystem>
  void DeclareInitializationDiscreteUpdateEvent(EventStatus (MySystem::*update)(const Context&,
                                                                                DiscreteValues*)
                                                    const) {
    AddTriggered(TriggerType::kInitialization, DiscreteEvent(update));
  }
  template <class MySystem>
  void DeclareInitializationUnrestrictedUpdateEvent(EventStatus (MySystem::*update)(const Context&,
                                                                                    State*) const) {
    AddTriggered(TriggerType::kInitialization, UnrestrictedEvent(update));
  }

  /// A witness function whose crossing triggers an unrestricted update (a reset).
  template <class MySystem>
  std::unique_ptr<WitnessFunction> MakeWitnessFunction(
      std::string description, WitnessDirection direction,
      double (MySystem::*calc)(const Context&) const,
      EventStatus (MySystem::*reset)(const Context&, State*) const) const {
    const MySystem* self = static_cast<const MySystem*>(this);
    Event event = UnrestrictedEvent(reset);
    event.trigger = TriggerType::kWitness;
    return std::make_unique<WitnessFunction>(
        this, std::move(description), direction,
        [self, calc](const Context& c) { return (self->*calc)(c); }, std::move(event));
  }
  /// A witness function whose crossing only triggers a publish (or nothing).
  template <class MySystem>
  std::unique_ptr<WitnessFunction> MakeWitnessFunction(
      std::string description, WitnessDirection direction,
      double (MySystem::*calc)(const Context&) const,
      EventStatus (MySystem::*publish)(const Context&) const = nullptr) const {
    const MySystem* self = static_cast<const MySystem*>(this);
    Event event;
    if (publish != nullptr) event = PublishEvent(publish);
    event.trigger = TriggerType::kWitness;
    return std::make_unique<WitnessFunction>(
        this, std::move(description), direction,
        [self, calc](const Context& c) { return (self->*calc)(c); }, std::move(event));
  }

  // ---- hooks ----
  virtual void DoCalcTimeDerivatives(const Context& context, Eigen::VectorXd* derivatives) const;
  virtual void DoGetWitnessFunctions(const Context& context,
                                     std::vector<const WitnessFunction*>* witnesses) const;

  const AbstractValue& DoEvalOutput(const Context& context, int index) const final;

 private:
  using CalcFunction = std::function<void(const Context&, AbstractValue*)>;

  const OutputPort& AddVectorOutput(std::string name, int size, CalcFunction calc,
                                    unsigned prerequisites);
  const OutputPort& AddOutput(std::string name, PortDataType type, int size,
                              std::unique_ptr<AbstractValue> model, CalcFunction calc,
                              unsigned prerequisites);
  void AddPeriodic(double period, double offset, Event event);
  void AddTriggered(TriggerType trigger, Event event);
  AbstractValue& MutableCacheSlotValue(const Context& context, int index) const;

  template <class MySystem>
  Event DiscreteEvent(EventStatus (MySystem::*update)(const Context&, DiscreteValues*)
                          const) const {
    const MySystem* self = static_cast<const MySystem*>(this);
    Event e;
    e.kind = EventKind::kDiscreteUpdate;
    e.discrete_update = [self, update](const Context& c, DiscreteValues* d) {
      return (self->*update)(c, d);
    };
    return e;
  }
  template <class MySystem>
  Event UnrestrictedEvent(EventStatus (MySystem::*update)(const Context&, State*) const) const {
    const MySystem* self = static_cast<const MySystem*>(this);
    Event e;
    e.kind = EventKind::kUnrestrictedUpdate;
    e.unrestricted_update = [self, update](const Context& c, State* s) {
      return (self->*update)(c, s);
    };
    return e;
  }
  template <class MySystem>
  Event PublishEvent(EventStatus (MySystem::*publish)(const Context&) const) const {
    const MySystem* self = static_cast<const MySystem*>(this);
    Event e;
    e.kind = EventKind::kPublish;
    e.publish = [self, publish](const Context& c) { return (self->*publish)(c); };
    return e;
  }

  Eigen::VectorXd default_continuous_;
  std::vector<Eigen::VectorXd> default_discrete_;
  AbstractValues default_abstract_;
  std::vector<Eigen::VectorXd> default_numeric_parameters_;
  AbstractValues default_abstract_parameters_;
  std::vector<CalcFunction> output_calcs_;
  std::vector<unsigned> output_prerequisites_;
  std::vector<std::unique_ptr<AbstractValue>> cache_models_;
  std::vector<Event> events_;
};

}  // namespace hpomdp
