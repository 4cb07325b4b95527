#pragma once
// VTK reports trouble through its error and warning events, printed to the
// terminal unless someone listens.  The readers and writers of io/ listen
// with a VtkMessageCollector so that the messages end up in their FatalError.
#include <vtkCommand.h>
#include <vtkObject.h>

#include <string>

namespace isph
{

// Collects VTK's error and warning messages instead of letting them go to the
// terminal, so that they end up in the FatalError.
class VtkMessageCollector : public vtkCommand
{
public:
    static VtkMessageCollector* New() { return new VtkMessageCollector; }

    void Execute(vtkObject*, unsigned long event, void* callData) override
    {
        if (event == vtkCommand::ErrorEvent)
        {
            ++errors;
        }
        if (callData != nullptr)
        {
            std::string message(static_cast<const char*>(callData));
            while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
            {
                message.pop_back();
            }
            if (!messages.empty())
            {
                messages += "; ";
            }
            messages += message;
        }
    }

    int errors = 0;
    std::string messages;
};

inline void observe(vtkObject* object, VtkMessageCollector* collector)
{
    object->AddObserver(vtkCommand::ErrorEvent, collector);
    object->AddObserver(vtkCommand::WarningEvent, collector);
}

} // namespace isph
