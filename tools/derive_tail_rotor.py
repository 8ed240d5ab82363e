#!/usr/bin/env python3
# The tail rotor's blade-element integrals in closed form (include/rotorsim/aircraft/tail_rotor.hpp): thrust,
# the 1P flap moments and the torque of a centre-hinged rigid blade with pitch-flap coupling K = tan(delta3),
# uniform inflow, root cut-out x0. Needs sympy (pip install sympy). Prints the expressions the header quotes.
import sympy as sp
x,psi,mu,lam,th0,tw,K,b1c,b1s,x0,a,d = sp.symbols('x psi mu lam th0 tw K b1c b1s x0 a delta', real=True)
beta = b1c*sp.cos(psi)+b1s*sp.sin(psi)
dbeta = sp.diff(beta,psi)
theta = th0 + tw*(x-sp.Rational(3,4)) - K*beta
UT = x + mu*sp.sin(psi)
UP = lam + x*dbeta + mu*beta*sp.cos(psi)
F = sp.expand(UT**2*theta - UP*UT)
def avg(expr):
    e = sp.integrate(sp.expand(expr),(psi,0,2*sp.pi))/(2*sp.pi)
    return sp.simplify(sp.integrate(e,(x,x0,1)))
T = sp.expand(avg(F))
M1c = sp.expand(2*avg(x*F*sp.cos(psi)))
M1s = sp.expand(2*avg(x*F*sp.sin(psi)))
Q = sp.expand(avg(x*(a*(theta*UP*UT - UP**2) + d*UT**2)))
for name,e in [('T',T),('M1c',M1c),('M1s',M1s)]:
    print(name,'=',sp.collect(e,[b1c,b1s]))
print('Q =',sp.collect(Q,[b1c,b1s,a,d]))
# coefficient matrix
A = sp.Matrix([[sp.diff(M1c,b1c),sp.diff(M1c,b1s)],[sp.diff(M1s,b1c),sp.diff(M1s,b1s)]])
rhs = -sp.Matrix([M1c.subs({b1c:0,b1s:0}), M1s.subs({b1c:0,b1s:0})])
print('A =',sp.simplify(A))
print('rhs =',sp.simplify(rhs))
sol = sp.solve([M1c, M1s], [b1c, b1s], dict=True)[0]
print('beta1c =', sp.factor(sol[b1c]))
print('beta1s =', sp.factor(sol[b1s]))
print('K=0, x0=0: beta1c =', sp.simplify(sol[b1c].subs({K: 0, x0: 0})))
