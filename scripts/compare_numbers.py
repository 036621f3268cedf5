#!/usr/bin/env python3
"""Compares two folders written by scripts/scene_numbers.sh: per scene and robot, the distance and
the forward speed U before and after, with the relative change of U.
usage: scripts/compare_numbers.py BEFORE_DIR AFTER_DIR"""
import sys,os
a,b=sys.argv[1],sys.argv[2]
def parse(p):
    rows={}
    if not os.path.exists(p): return rows
    on=False
    for l in open(p).read().splitlines():
        if l.startswith('robot '): on=True; continue
        if l.startswith('U:') or not l.strip(): on=False; continue
        if on: f=l.split(); rows[f[0]]=f
    return rows
for n in sorted(os.listdir(a)):
    ra,rb=parse(os.path.join(a,n)),parse(os.path.join(b,n))
    for r in ra:
        fa=ra[r]; fb=rb.get(r)
        da,ua=fa[2],fa[3]; db,ub=(fb[2],fb[3]) if fb else ('-','-')
        try: ch='%+.2f%%'%(100*(float(ub)-float(ua))/float(ua)) if float(ua)!=0 else ''
        except: ch=''
        print(f"{n[:-4]:36s} {r:13s} dist {da:>8s} -> {db:>8s}  U {ua:>7s} -> {ub:>7s} {ch}")
