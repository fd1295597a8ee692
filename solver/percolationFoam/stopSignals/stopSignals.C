#include "stopSignals.H"

#include "error.H"

#include <csignal>
#include <cstring>
#include <utility>

namespace
{

const std::pair<const char*, int> signalTable[] =
{
    {"TERM", SIGTERM},
    {"INT", SIGINT},
    {"HUP", SIGHUP},
    {"USR1", SIGUSR1},
    {"USR2", SIGUSR2},
    {"XCPU", SIGXCPU}
};

volatile std::sig_atomic_t receivedSignal = 0;

extern "C" void recordSignal(int signo)
{
    if (receivedSignal == 0)
    {
        receivedSignal = signo;
    }
}

} // namespace


Foam::wordList Foam::demSignalNames()
{
    wordList names;
    for (const auto& s : signalTable)
    {
        names.append(word(s.first));
    }
    return names;
}


void Foam::stopSignals::install(const wordList& names)
{
    for (const word& n : names)
    {
        for (const auto& s : signalTable)
        {
            if (n == s.first)
            {
                struct sigaction act;
                std::memset(&act, 0, sizeof(act));
                act.sa_handler = recordSignal;
                sigemptyset(&act.sa_mask);
                act.sa_flags = SA_RESTART;
                if (sigaction(s.second, &act, nullptr) != 0)
                {
                    FatalErrorInFunction
                        << "Cannot install the handler of SIG" << n
                        << " (stopOnSignals)" << exit(FatalError);
                }
            }
        }
    }
}


int Foam::stopSignals::received()
{
    return receivedSignal;
}


Foam::word Foam::stopSignals::name(int signo)
{
    for (const auto& s : signalTable)
    {
        if (s.second == signo)
        {
            return word("SIG") + s.first;
        }
    }
    return word("signal ") + Foam::name(signo);
}

// ************************************************************************* //
