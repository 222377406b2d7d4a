#!/usr/bin/env python3
"""Generates the GL entry points that differ only in suffix (glColor3ub ... glColor4dv).

Signatures come from the Khronos registry (gl.xml, Debian package khronos-api); what each family
means comes from the tables below. Output: src/gl/generated/entry_points.cpp, checked in; the test
`GlGenerated.UpToDate` re-runs this script and fails if the checked-in file differs.

Usage: gen-gl-entrypoints.py [--registry gl.xml] [--output FILE]
"""
import argparse
import sys
import xml.etree.ElementTree as ET

TYPES = {'b': 'GLbyte', 's': 'GLshort', 'i': 'GLint', 'f': 'GLfloat', 'd': 'GLdouble',
         'ub': 'GLubyte', 'us': 'GLushort', 'ui': 'GLuint'}

# Attribute families: (base, sizes, type suffixes, conversion, defaults for missing components,
# leading arguments passed through, canonical call, aliases).
# conversion: 'color' = Table 2.9 (unsigned c/(2^b-1), signed (2c+1)/(2^b-1)); 'plain' = as float.
ATTRIBUTES = [
    ('Vertex', (2, 3, 4), 'sifd', 'plain', (0, 0, 0, 1), '', 'vertex', ()),
    ('Color', (3, 4), ['b', 's', 'i', 'f', 'd', 'ub', 'us', 'ui'], 'color', (0, 0, 0, 1), '',
     'color', ()),
    ('SecondaryColor', (3,), ['b', 's', 'i', 'f', 'd', 'ub', 'us', 'ui'], 'color', (0, 0, 0), '',
     'secondary_color', ('EXT',)),
    ('Normal', (3,), 'bsifd', 'color', (0, 0, 0), '', 'normal', ()),
    ('TexCoord', (1, 2, 3, 4), 'sifd', 'plain', (0, 0, 0, 1), '', 'tex_coord', ()),
    ('MultiTexCoord', (1, 2, 3, 4), 'sifd', 'plain', (0, 0, 0, 1), 'target', 'multi_tex_coord',
     ('ARB',)),
    ('FogCoord', (None,), 'fd', 'plain', (0,), '', 'fog_coord', ('EXT',)),
    ('Index', (None,), ['s', 'i', 'f', 'd', 'ub'], 'plain', (0,), '', 'index', ()),
    # Raster position (spec 2.13; GL 1.4 WindowPos), api_raster_pos.cpp.
    ('RasterPos', (2, 3, 4), 'sifd', 'plain', (0, 0, 0, 1), '', 'raster_pos', ()),
    ('WindowPos', (2, 3), 'sifd', 'plain', (0, 0, 0), '', 'window_pos', ('ARB', 'MESA')),
]

# Parameter families: glLight{f,i}[v](light, pname, params) -> api::light(light, pname, Params).
# (base, suffixes, scalar forms?, canonical call, aliases)
PARAMETERS = [
    ('Light', 'fi', True, 'light', ()),
    ('LightModel', 'fi', True, 'light_model', ()),
    ('Material', 'fi', True, 'material', ()),
    ('TexEnv', 'fi', True, 'tex_env', ()),
    ('TexParameter', 'fi', True, 'tex_parameter', ()),
    ('TexGen', 'fid', True, 'tex_gen', ()),
    ('Fog', 'fi', True, 'fog', ()),
    ('PointParameter', 'fi', True, 'point_parameter', ('ARB', 'EXT')),
]

# Queries: glGet{Light,Material,...}{f,i}v(a, pname, out) -> api::get_light(a, pname, Out).
QUERIES = [
    ('GetLight', 'fi', 'get_light'),
    ('GetMaterial', 'fi', 'get_material'),
    ('GetTexEnv', 'fi', 'get_tex_env'),
    ('GetTexParameter', 'fi', 'get_tex_parameter'),
    ('GetTexLevelParameter', 'fi', 'get_tex_level_parameter'),
    ('GetTexGen', 'fid', 'get_tex_gen'),
    ('GetMap', 'fdi', 'get_map'),  # evaluators (api_eval.hpp)
]
# Evaluators (spec 5.1, api_eval.hpp): glFoo{f,d} pass their arguments through unchanged;
# vector forms glEvalCoord{1,2}{f,d}v pass the array's 1 or 2 components.
# (base, suffixes, components of the vector form or None, canonical call)
EVALUATORS = [
    ('EvalCoord1', 'fd', 1, 'eval_coord1'),
    ('EvalCoord2', 'fd', 2, 'eval_coord2'),
    ('MapGrid1', 'fd', None, 'map_grid1'),
    ('MapGrid2', 'fd', None, 'map_grid2'),
    ('Map1', 'fd', None, 'map1'),
    ('Map2', 'fd', None, 'map2'),
]
STATE_QUERIES = [('GetBooleanv', 'GLboolean'), ('GetIntegerv', 'GLint'),
                 ('GetFloatv', 'GLfloat'), ('GetDoublev', 'GLdouble')]
QUERY_KIND = {'f': 'Float', 'i': 'Int', 'd': 'Double'}


def load_registry(path):
    root = ET.parse(path).getroot()
    commands = {}
    for c in root.find('commands'):
        proto = c.find('proto')
        name = proto.find('name').text
        ret = ''.join(proto.itertext()).rsplit(name, 1)[0].strip()
        params = []
        for p in c.findall('param'):
            text = ''.join(p.itertext()).strip()
            pname = p.find('name').text
            params.append((text, pname))
        commands[name] = (ret, params)
    return commands


class Emitter:
    def __init__(self, registry):
        self.registry = registry
        self.lines = []
        self.names = []

    def function(self, name, body):
        ret, params = self.registry[name]
        plist = ', '.join(t for t, _ in params) or 'void'
        self.lines.append(f'{ret} GLAPIENTRY {name}({plist}) {{ {body} }}')
        self.names.append(name)

    def params_of(self, name):
        return [n for _, n in self.registry[name][1]]


def emit_attributes(em):
    for base, sizes, types, conv, defaults, lead, call, aliases in ATTRIBUTES:
        arity = len(defaults)
        for size in sizes:
            n = size or 1
            for t in types:
                conv_fn = 'to_color' if conv == 'color' else 'to_float'
                for vector in (False, True):
                    stem = f'gl{base}{size or ""}{t}{"v" if vector else ""}'
                    for suffix in ('',) + aliases:
                        name = stem + suffix
                        if name not in em.registry:
                            continue
                        ps = em.params_of(name)
                        leading = ps[:1] if lead else []
                        data = ps[len(leading):]
                        if vector:
                            comps = [f'{conv_fn}({data[0]}[{k}])' for k in range(n)]
                        else:
                            comps = [f'{conv_fn}({p})' for p in data]
                        comps += [f'{float(d)!r}f' for d in defaults[n:arity]]
                        args = ', '.join(leading + comps)
                        em.function(name, f'api::{call}({args});')


def emit_rect(em):
    for t in 'sifd':
        for vector in (False, True):
            name = f'glRect{t}{"v" if vector else ""}'
            ps = em.params_of(name)
            if vector:
                args = f'to_float({ps[0]}[0]), to_float({ps[0]}[1]), ' \
                       f'to_float({ps[1]}[0]), to_float({ps[1]}[1])'
            else:
                args = ', '.join(f'to_float({p})' for p in ps)
            em.function(name, f'api::rect({args});')


def emit_edge_flag(em):
    em.function('glEdgeFlag', 'api::edge_flag(flag != GL_FALSE);')
    em.function('glEdgeFlagv', 'api::edge_flag(flag[0] != GL_FALSE);')


def emit_parameters(em):
    for base, suffixes, scalar, call, aliases in PARAMETERS:
        for t in suffixes:
            kind = QUERY_KIND[t]
            for vector in ((False, True) if scalar else (True,)):
                stem = f'gl{base}{t}{"v" if vector else ""}'
                for suffix in ('',) + aliases:
                    name = stem + suffix
                    if name not in em.registry:
                        continue
                    ps = em.params_of(name)
                    lead, value = ps[:-1], ps[-1]
                    if vector:
                        params = f'Params::vector({value})'
                    else:
                        params = f'Params::scalar({value})'
                    args = ', '.join(lead + [params])
                    em.function(name, f'api::{call}({args});')
        del kind


def emit_queries(em):
    for base, suffixes, call in QUERIES:
        for t in suffixes:
            name = f'gl{base}{t}v'
            ps = em.params_of(name)
            lead, out = ps[:-1], ps[-1]
            args = ', '.join(lead + [f'Out({out})'])
            em.function(name, f'api::{call}({args});')
    for name, _ in STATE_QUERIES:
        ps = em.params_of('gl' + name)
        em.function('gl' + name, f'api::get({ps[0]}, Out({ps[1]}));')


def emit_evaluators(em):
    for base, suffixes, vector_size, call in EVALUATORS:
        for t in suffixes:
            name = f'gl{base}{t}'
            em.function(name, f'api::{call}({", ".join(em.params_of(name))});')
            if vector_size:
                name += 'v'
                p = em.params_of(name)[0]
                args = ', '.join(f'{p}[{k}]' for k in range(vector_size))
                em.function(name, f'api::{call}({args});')


HEADER = '''// GENERATED by scripts/gen-gl-entrypoints.py from gl.xml: do not edit by hand.
// Every GL entry point that differs from its family only in suffix, forwarding to one canonical
// function in gl/api.hpp with the argument conversions of spec Table 2.9.
#include "gl/api.hpp"
#include "gl/api_eval.hpp"
#include "gl/conversions.hpp"

using namespace candela::gl;

extern "C" {
'''


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--registry', default='/usr/share/khronos-api/gl.xml')
    ap.add_argument('--output', default='-')
    args = ap.parse_args()
    em = Emitter(load_registry(args.registry))
    emit_attributes(em)
    emit_rect(em)
    emit_edge_flag(em)
    emit_parameters(em)
    emit_queries(em)
    emit_evaluators(em)
    text = HEADER + '\n'.join(em.lines) + '\n\n} // extern "C"\n'
    if args.output == '-':
        sys.stdout.write(text)
    else:
        with open(args.output, 'w') as f:
            f.write(text)


if __name__ == '__main__':
    main()
