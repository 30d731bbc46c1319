#pragma once
// Time stamp counter frequency, measured against the steady clock (the TSC runs at a fixed
// rate on every x86 server this targets; core clock frequency is a different thing).
namespace velobench {
double tscHz();  // measured once, about 20 ms
}
