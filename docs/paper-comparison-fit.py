from sympy import *
s,D,bm2,ys1,ys2=symbols('s Delta b_mu2 ys1 ys2')
R0=2; mt1=Rational(3,2); mt2=Rational(9,2); at=1
mu1=Rational(1,12); mu2=Rational(2,5)
mb={ (1,1):Rational(3,2),(1,2):108,(2,1):Rational(3,2),(2,2):Rational(45,2)}
def bell(j,a,x):
    # x list x1..
    from sympy.functions.combinatorial.numbers import bell as B
    return B(j,a,x[:j-a+1])
def run(Y11,Y21):
    n=3;p=2
    Y={};Z={};P={}
    Y[(1,1)]=Y11;Y[(2,1)]=Y21;Y[(3,1)]=R0
    for j in [1,2]:
        for i in [1,2,3]:
            if j>1:
                Y[(i,j)]=expand(at*s*sum(Y[(b,j-1)] for b in range(i+1,n+1))+P[j-1])
            z=Y[(i,j)]
            if i>=2:
                z+= sum(mb[(i-1,a)]*bell(j,a,[Z[(i-1,k)] for k in range(1,j+1)]) for a in range(1,j+1))
            Z[(i,j)]=expand(z)
        P[j]=expand(sum(bell(j,q,[Z[(3,k)] for k in range(1,j+1)])*[mt1,mt2][q-1]*s**q for q in range(1,j+1)))
    return P
# paper definitions, symbolic Delta and b_mu2
P=run(D*(2+Rational(4,5)*s)+at*s*(bm2+mu1), D*(2+Rational(4,5)*s)+at*s*mu2)
for j in [1,2]:
    print(j,[collect(P[j],s).coeff(s,k) for k in range(1,2*j+1)])
Dv=Rational(5,14)+Rational(1,28) # placeholder
c0,c1,e0,e1=symbols('c0 c1 e0 e1')
P=run(c0+c1*s, e0+e1*s)
target={1:[4.35,7.91],2:[26.2,396,1147.2,125.2]}
eqs=[]
for j in [1,2]:
    co=[collect(P[j],s).coeff(s,k) for k in range(1,2*j+1)]
    for k,c in enumerate(co): eqs.append(c-target[j][k]); print(j,k+1,c)
import itertools
for combo in itertools.combinations(range(6),4):
    try:
        sol=nsolve([eqs[i] for i in combo],[c0,c1,e0,e1],[0.24,0.3,0.24,0.5],tol=1e-20,maxsteps=200)
        res=[float(eqs[i].subs(dict(zip([c0,c1,e0,e1],sol)))) for i in range(6)]
        print(combo,[float(x) for x in sol],[round(r,3) for r in res])
    except Exception as ex:
        print(combo,'fail')
