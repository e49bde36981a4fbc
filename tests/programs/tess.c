/* tess: polygon tessellation through GLU. Left: a rectangle with a
   triangular hole (two contours), compiled once into a display list.
   Right: a self-intersecting five-pointed star with a colour per vertex; the
   tessellator calls the combine callback at the five crossings, where a new
   vertex gets the weighted mix of the four original colours. 'w' cycles the
   winding rule (ODD, NONZERO, POSITIVE, NEGATIVE, ABS_GEQ_TWO), 'b' toggles
   GLU_TESS_BOUNDARY_ONLY (outlines of the regions instead of triangles). */
#include <stdio.h>
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

#ifndef CALLBACK
#define CALLBACK
#endif

static GLUtesselator *tobj;
static GLuint rectList;
static const GLenum rules[] = {
    GLU_TESS_WINDING_ODD, GLU_TESS_WINDING_NONZERO, GLU_TESS_WINDING_POSITIVE,
    GLU_TESS_WINDING_NEGATIVE, GLU_TESS_WINDING_ABS_GEQ_TWO
};
static int rule = 0;
static int boundaryOnly = 0;

/* new vertices made by the combine callback: x, y, z, r, g, b each */
static GLdouble combined[64][6];
static int numCombined = 0;

static void CALLBACK beginCallback(GLenum which)
{
    glBegin(which);
}

static void CALLBACK endCallback(void)
{
    glEnd();
}

static void CALLBACK errorCallback(GLenum code)
{
    fprintf(stderr, "tess: tessellation error: %s\n", gluErrorString(code));
    exit(1);
}

/* vertex data of the star: position then colour */
static void CALLBACK colourVertex(void *data)
{
    const GLdouble *v = (const GLdouble *)data;
    glColor3dv(v + 3);
    glVertex3dv(v);
}

static void CALLBACK combineCallback(GLdouble coords[3], void *vertexData[4],
                                     GLfloat weight[4], void **out)
{
    GLdouble *v;
    int i, k;
    if (numCombined == 64) {
        fprintf(stderr, "tess: too many combined vertices\n");
        exit(1);
    }
    v = combined[numCombined++];
    v[0] = coords[0];
    v[1] = coords[1];
    v[2] = coords[2];
    for (i = 3; i < 6; i++) {
        v[i] = 0.0;
        for (k = 0; k < 4; k++)
            if (vertexData[k]) v[i] += weight[k] * ((GLdouble *)vertexData[k])[i];
    }
    *out = v;
}

static void makeRectangle(void)
{
    static GLdouble rect[4][3] = {
        { 20.0, 40.0, 0.0 }, { 130.0, 40.0, 0.0 }, { 130.0, 160.0, 0.0 }, { 20.0, 160.0, 0.0 }
    };
    static GLdouble hole[3][3] = {
        { 50.0, 70.0, 0.0 }, { 75.0, 130.0, 0.0 }, { 100.0, 70.0, 0.0 }
    };
    int i;

    gluTessCallback(tobj, GLU_TESS_VERTEX, (void (CALLBACK *)(void))glVertex3dv);
    rectList = glGenLists(1);
    glNewList(rectList, GL_COMPILE);
    glColor3f(0.3f, 0.6f, 1.0f);
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, GLU_TESS_WINDING_ODD);
    gluTessBeginPolygon(tobj, NULL);
    gluTessBeginContour(tobj);
    for (i = 0; i < 4; i++) gluTessVertex(tobj, rect[i], rect[i]);
    gluTessEndContour(tobj);
    gluTessBeginContour(tobj);
    for (i = 0; i < 3; i++) gluTessVertex(tobj, hole[i], hole[i]);
    gluTessEndContour(tobj);
    gluTessEndPolygon(tobj);
    glEndList();
}

static void drawStar(void)
{
    /* the points of a pentagram in drawing order (every second corner) */
    static GLdouble star[5][6] = {
        { 225.0, 170.0, 0.0, 1.0, 0.2, 0.2 },
        { 252.0, 45.0, 0.0, 1.0, 1.0, 0.2 },
        { 160.0, 130.0, 0.0, 0.2, 1.0, 0.2 },
        { 290.0, 130.0, 0.0, 0.2, 1.0, 1.0 },
        { 198.0, 45.0, 0.0, 0.8, 0.3, 1.0 }
    };
    int i;

    numCombined = 0;
    gluTessCallback(tobj, GLU_TESS_VERTEX, (void (CALLBACK *)(void))colourVertex);
    gluTessProperty(tobj, GLU_TESS_WINDING_RULE, rules[rule]);
    gluTessProperty(tobj, GLU_TESS_BOUNDARY_ONLY, boundaryOnly ? GL_TRUE : GL_FALSE);
    gluTessBeginPolygon(tobj, NULL);
    gluTessBeginContour(tobj);
    for (i = 0; i < 5; i++) gluTessVertex(tobj, star[i], star[i]);
    gluTessEndContour(tobj);
    gluTessEndPolygon(tobj);
    gluTessProperty(tobj, GLU_TESS_BOUNDARY_ONLY, GL_FALSE);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    glCallList(rectList);
    drawStar();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 310.0, 0.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'w': rule = (rule + 1) % 5; break;
    case 'b': boundaryOnly = !boundaryOnly; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(310, 200);
    glutCreateWindow("tess");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);

    tobj = gluNewTess();
    gluTessCallback(tobj, GLU_TESS_BEGIN, (void (CALLBACK *)(void))beginCallback);
    gluTessCallback(tobj, GLU_TESS_END, (void (CALLBACK *)(void))endCallback);
    gluTessCallback(tobj, GLU_TESS_ERROR, (void (CALLBACK *)(void))errorCallback);
    gluTessCallback(tobj, GLU_TESS_COMBINE, (void (CALLBACK *)(void))combineCallback);
    makeRectangle();

    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
