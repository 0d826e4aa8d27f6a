#pragma once
// The simulated WAM's libbarrett: a System and its typed Inputs and Outputs. An Output's value
// is a pointer to data its system owns (Value::setData) or a copy (Value::setValue); an Input
// reads the Output it is connected to. The execution manager runs a managed system's operate()
// once a tick (System::update).
#include <stdexcept>
#include <string>

namespace barrett {
namespace systems {

class ExecutionManager;

class System {
 public:
  template <typename T>
  class Input;
  template <typename T>
  class Output;

  explicit System(const std::string& sysName = "System") : name_(sysName) {}
  virtual ~System();
  System(const System&) = delete;
  System& operator=(const System&) = delete;

  const std::string& getName() const { return name_; }
  bool isExecutionManaged() const { return execution_manager_ != NULL; }
  // The execution manager's call: operate() once for tick `tick`, however often it is pulled.
  void update(long tick) {
    if (tick == last_tick_) return;
    last_tick_ = tick;
    operate();
  }

 protected:
  virtual void operate() = 0;
  // Stops the execution manager calling this system; a derived destructor calls it first, so
  // that operate() never runs on a half-destroyed object.
  void mandatoryCleanUp();

 private:
  friend class ExecutionManager;
  std::string name_;
  ExecutionManager* execution_manager_ = NULL;
  long last_tick_ = -1;
};

template <typename T>
class System::Output {
 public:
  class Value {
   public:
    void setData(const T* newData) { data_ = newData; }
    void setValue(const T& newValue) {
      own_ = newValue;
      data_ = &own_;
    }
    void setValueUndefined() { data_ = NULL; }

   private:
    friend class Output;
    Value() = default;
    const T* data_ = NULL;
    T own_;
  };

  Output(System* parentSystem, Value** valuePtr) : parent_(parentSystem) { *valuePtr = &value_; }
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  System* parentSystem() const { return parent_; }
  bool valueDefined() const { return value_.data_ != NULL; }
  const T& value() const { return *value_.data_; }

 private:
  System* parent_;
  Value value_;
};

template <typename T>
class System::Input {
 public:
  explicit Input(System* parentSys) : parent_(parentSys) {}
  Input(const Input&) = delete;
  Input& operator=(const Input&) = delete;

  bool isConnected() const { return output_ != NULL; }
  bool valueDefined() const { return output_ != NULL && output_->valueDefined(); }
  // Throws std::logic_error when the value is undefined, as libbarrett does.
  const T& getValue() const {
    if (!valueDefined())
      throw std::logic_error("simulated libbarrett: input of '" + parent_->getName() +
                             "' has no value");
    return output_->value();
  }
  void connectTo(const Output<T>& output) { output_ = &output; }

 private:
  System* parent_;
  const Output<T>* output_ = NULL;
};

}  // namespace systems
}  // namespace barrett
