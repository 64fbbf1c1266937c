import re, statistics as st
import sys
B=(sys.argv[1] if len(sys.argv) > 1 else "/tmp/kcmp/bench") + "/"
def world(v):
    rows={}
    for line in open(B+f'world.{v}.txt'):
        if line.startswith('| ') and line[2].isdigit():
            c=[x.strip() for x in line.strip().strip('|').split('|')]
            rows.setdefault(int(c[0]),[]).append([float(x) for x in c[1:5]])
    return rows
def opt(v):
    rows={}
    for line in open(B+f'optimum.{v}.txt'):
        if line.startswith('| ') and line[2].isdigit():
            c=[x.strip() for x in line.strip().strip('|').split('|')]
            rows.setdefault(int(c[0]),[]).append((float(c[2]), c[4], c[5]))
    return rows
def vis(v):
    rows={}; last=None
    for line in open(B+f'vis.{v}.txt'):
        m=re.search(r' ([0-9.]+)s$', line.strip())
        if line.startswith('cpu'):
            u,s_=map(float,line.split()[1:]); rows[last][-1].append(u+s_)
        elif m:
            key=line.split(' obstacles')[0].split(' reached')[0]; last=key
            rows.setdefault(key,[]).append([float(m.group(1)), re.sub(r' [0-9.]+s$','',line.strip())])
    return rows
m=lambda xs: st.median(xs)
wo,wn=world('old'),world('new')
print("world: N | col | old med | new med | new/old | old min | new min")
for n in sorted(wo):
    for j,name in enumerate(['build ms','first contact us','follow squeeze us','follow sealed us']):
        o=[r[j] for r in wo[n]]; nn=[r[j] for r in wn[n]]
        if m(o)>0: print(n, name, m(o), m(nn), round(m(nn)/m(o),3), min(o), min(nn), len(o), len(nn))
oo,on=opt('old'),opt('new')
for n in sorted(oo):
    o=[r[0] for r in oo[n]]; nn=[r[0] for r in on[n]]
    print('optimum', n, m(o), m(nn), round(m(nn)/m(o),3), min(o), min(nn), set(r[1:] for r in oo[n]), set(r[1:] for r in on[n]))
vo,vn=vis('old'),vis('new')
for k in vo:
    o=[r[0] for r in vo[k]]; nn=[r[0] for r in vn[k]]; oc=[r[2] for r in vo[k]]; nc=[r[2] for r in vn[k]]
    print('vis', k, 'wall', m(o), m(nn), round(m(nn)/m(o),3), 'cpu', m(oc), m(nc), 'same outcome', set(r[1] for r in vo[k])==set(r[1] for r in vn[k]))
