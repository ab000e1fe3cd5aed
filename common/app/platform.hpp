// What a chapter's main does first on its platform. On Windows: the arguments as UTF-8 (a
// student's folder may be C:\Users\Ioana Ştefănescu\Desktop; the narrow argv main receives is in
// the ANSI code page) and the console set to UTF-8 for what we print. With glibc: the heap's top
// kept rather than handed back after every frame (see platform.cpp).
#pragma once

namespace lab {

void platformStart(int& argc, char**& argv);
// The exit status, after (on Windows) keeping a console of its own open on failure: a program
// started by a double-click would otherwise close its window before the error can be read.
int platformFinish(int status);

}  // namespace lab
