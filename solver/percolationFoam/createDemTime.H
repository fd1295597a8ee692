// OpenFOAM's createTime.H with Foam::demRunTime (a Time whose start can be
// moved to an earlier folder when the start folder's checkpoint is damaged)

Foam::Info<< "Create time\n" << Foam::endl;

Foam::demRunTime runTime(Foam::Time::controlDictName, args);
