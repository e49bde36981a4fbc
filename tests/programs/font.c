/* font: a home-made bitmap font. Each glyph is drawn below as 5x7 ASCII art,
   turned at start-up into a 10x14 glBitmap (every dot doubled), and compiled
   into one display list per character, at list base + character code, so a
   whole string is drawn with glListBase + glCallLists. Typing adds letters
   to the last line (lower case is shown as upper case), backspace removes
   one, enter starts a new line. The raster colour is the colour current at
   glRasterPos, so each line sets its colour first. */
#include <stdlib.h>
#include <string.h>
#include <GL/glut.h>
#include <GL/glu.h>

struct glyph {
    char code;
    const char *rows[7]; /* top row first; '#' is a set dot */
};

static const struct glyph glyphs[] = {
    { 'A', { ".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#" } },
    { 'B', { "####.", "#...#", "#...#", "####.", "#...#", "#...#", "####." } },
    { 'C', { ".###.", "#...#", "#....", "#....", "#....", "#...#", ".###." } },
    { 'D', { "####.", "#...#", "#...#", "#...#", "#...#", "#...#", "####." } },
    { 'E', { "#####", "#....", "#....", "####.", "#....", "#....", "#####" } },
    { 'F', { "#####", "#....", "#....", "####.", "#....", "#....", "#...." } },
    { 'G', { ".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####" } },
    { 'H', { "#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#" } },
    { 'I', { ".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###." } },
    { 'J', { "..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.." } },
    { 'K', { "#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#" } },
    { 'L', { "#....", "#....", "#....", "#....", "#....", "#....", "#####" } },
    { 'M', { "#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#" } },
    { 'N', { "#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#" } },
    { 'O', { ".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###." } },
    { 'P', { "####.", "#...#", "#...#", "####.", "#....", "#....", "#...." } },
    { 'Q', { ".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#" } },
    { 'R', { "####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#" } },
    { 'S', { ".####", "#....", "#....", ".###.", "....#", "....#", "####." } },
    { 'T', { "#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.." } },
    { 'U', { "#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###." } },
    { 'V', { "#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.." } },
    { 'W', { "#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#." } },
    { 'X', { "#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#" } },
    { 'Y', { "#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.." } },
    { 'Z', { "#####", "....#", "...#.", "..#..", ".#...", "#....", "#####" } },
    { '0', { ".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###." } },
    { '1', { "..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###." } },
    { '2', { ".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####" } },
    { '3', { "####.", "....#", "....#", ".###.", "....#", "....#", "####." } },
    { '4', { "...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#." } },
    { '5', { "#####", "#....", "####.", "....#", "....#", "#...#", ".###." } },
    { '6', { "..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###." } },
    { '7', { "#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..." } },
    { '8', { ".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###." } },
    { '9', { ".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.." } },
    { '.', { ".....", ".....", ".....", ".....", ".....", ".##..", ".##.." } },
    { '!', { "..#..", "..#..", "..#..", "..#..", "..#..", ".....", "..#.." } },
    { '-', { ".....", ".....", ".....", "#####", ".....", ".....", "....." } },
    { ' ', { ".....", ".....", ".....", ".....", ".....", ".....", "....." } },
};

#define GLYPH_W 10 /* pixels: 5 dots doubled */
#define GLYPH_H 14
#define ADVANCE 12

static GLuint fontBase;
static char typed[4][24];
static int line = 0;

/* one glyph -> a display list holding its glBitmap */
static void makeGlyph(const struct glyph *g)
{
    GLubyte bits[GLYPH_H][2]; /* 10 bits a row, in 2 bytes; bottom row first */
    int row, col;
    memset(bits, 0, sizeof bits);
    for (row = 0; row < 7; row++) {
        for (col = 0; col < 5; col++) {
            if (g->rows[6 - row][col] == '#') {
                int x;
                for (x = 2 * col; x < 2 * col + 2; x++) {
                    bits[2 * row][x / 8] |= (GLubyte)(0x80 >> (x % 8));
                    bits[2 * row + 1][x / 8] |= (GLubyte)(0x80 >> (x % 8));
                }
            }
        }
    }
    glNewList(fontBase + (GLuint)(unsigned char)g->code, GL_COMPILE);
    glBitmap(GLYPH_W, GLYPH_H, 0.0f, 0.0f, (GLfloat)ADVANCE, 0.0f, &bits[0][0]);
    glEndList();
}

static void makeFont(void)
{
    size_t i;
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    fontBase = glGenLists(128);
    for (i = 0; i < sizeof glyphs / sizeof glyphs[0]; i++) makeGlyph(&glyphs[i]);
}

static void printString(const char *s)
{
    glPushAttrib(GL_LIST_BIT);
    glListBase(fontBase);
    glCallLists((GLsizei)strlen(s), GL_UNSIGNED_BYTE, (const GLubyte *)s);
    glPopAttrib();
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 1.0f);
    glRasterPos2i(10, 170);
    printString("THE QUICK BROWN FOX");
    glColor3f(1.0f, 0.8f, 0.3f);
    glRasterPos2i(10, 150);
    printString("JUMPS OVER THE LAZY DOG!");
    glColor3f(0.5f, 1.0f, 0.5f);
    glRasterPos2i(10, 130);
    printString("0123456789 .-");
    glColor3f(0.5f, 0.8f, 1.0f);
    for (i = 0; i <= line; i++) {
        glRasterPos2i(10, 100 - 20 * i);
        printString(typed[i]);
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double)w, 0.0, (double)h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    size_t n = strlen(typed[line]);
    (void)x;
    (void)y;
    if (key == 27) exit(0);
    if (key == 8 || key == 127) {
        if (n > 0) typed[line][n - 1] = '\0';
    } else if (key == 13) {
        if (line < 3) line++;
    } else {
        if (key >= 'a' && key <= 'z') key = (unsigned char)(key - 'a' + 'A');
        if (n + 1 < sizeof typed[line]) {
            typed[line][n] = (char)key;
            typed[line][n + 1] = '\0';
        }
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 200);
    glutCreateWindow("font");
    glShadeModel(GL_FLAT);
    glClearColor(0.1f, 0.1f, 0.2f, 0.0f);
    makeFont();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
