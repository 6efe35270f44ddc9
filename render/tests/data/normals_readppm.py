import struct, sys
def read(path):
    d = open(path, 'rb').read()
    # header: P6, comments, width height, maxval
    parts = []; i = 2
    while len(parts) < 3:
        while d[i:i+1].isspace(): i += 1
        if d[i:i+1] == b'#':
            while d[i:i+1] != b'\n': i += 1
            continue
        j = i
        while not d[j:j+1].isspace(): j += 1
        parts.append(int(d[i:j])); i = j
    i += 1
    w, h, m = parts
    px = struct.unpack('>%dH' % (w*h*3), d[i:i+w*h*6])
    return w, h, [[px[(y*w+x)*3:(y*w+x)*3+3] for x in range(w)] for y in range(h)]

if __name__ == '__main__':
    w, h, px = read(sys.argv[1])
    for row in px:
        print(' '.join(str(p[0]) for p in row))
