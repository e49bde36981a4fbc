/* teapot_grid: a 4 x 3 grid of teapots with ambient, diffuse, specular and
   shininess varied across the grid (a material study). */
#include <GL/glut.h>

static void material(float ar, float ag, float ab, float dr, float dg, float db,
                     float sr, float sg, float sb, float shine)
{
    GLfloat a[4], d[4], s[4];
    a[0] = ar; a[1] = ag; a[2] = ab; a[3] = 1.0f;
    d[0] = dr; d[1] = dg; d[2] = db; d[3] = 1.0f;
    s[0] = sr; s[1] = sg; s[2] = sb; s[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, a);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, d);
    glMaterialfv(GL_FRONT, GL_SPECULAR, s);
    glMaterialf(GL_FRONT, GL_SHININESS, shine * 128.0f);
}

static void teapot(float x, float y)
{
    glPushMatrix();
    glTranslatef(x, y, 0.0f);
    glutSolidTeapot(1.5);
    glPopMatrix();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* row 1: metals */
    material(0.33f, 0.22f, 0.03f, 0.78f, 0.57f, 0.11f, 0.99f, 0.94f, 0.81f, 0.22f); teapot(2.5f, 13.0f);
    material(0.21f, 0.13f, 0.05f, 0.71f, 0.43f, 0.18f, 0.39f, 0.27f, 0.17f, 0.2f); teapot(7.5f, 13.0f);
    material(0.25f, 0.25f, 0.25f, 0.4f, 0.4f, 0.4f, 0.77f, 0.77f, 0.77f, 0.6f); teapot(12.5f, 13.0f);
    material(0.19f, 0.07f, 0.02f, 0.7f, 0.27f, 0.08f, 0.26f, 0.14f, 0.09f, 0.1f); teapot(17.5f, 13.0f);
    /* row 2: stones */
    material(0.02f, 0.17f, 0.02f, 0.08f, 0.61f, 0.08f, 0.63f, 0.73f, 0.63f, 0.6f); teapot(2.5f, 8.0f);
    material(0.14f, 0.22f, 0.16f, 0.54f, 0.89f, 0.63f, 0.32f, 0.32f, 0.32f, 0.1f); teapot(7.5f, 8.0f);
    material(0.05f, 0.05f, 0.07f, 0.18f, 0.17f, 0.23f, 0.33f, 0.33f, 0.35f, 0.3f); teapot(12.5f, 8.0f);
    material(0.25f, 0.21f, 0.21f, 1.0f, 0.83f, 0.83f, 0.3f, 0.3f, 0.3f, 0.09f); teapot(17.5f, 8.0f);
    /* row 3: plastics */
    material(0.0f, 0.0f, 0.0f, 0.01f, 0.01f, 0.01f, 0.5f, 0.5f, 0.5f, 0.25f); teapot(2.5f, 3.0f);
    material(0.0f, 0.1f, 0.06f, 0.0f, 0.51f, 0.51f, 0.5f, 0.5f, 0.5f, 0.25f); teapot(7.5f, 3.0f);
    material(0.0f, 0.0f, 0.0f, 0.5f, 0.0f, 0.0f, 0.7f, 0.6f, 0.6f, 0.25f); teapot(12.5f, 3.0f);
    material(0.0f, 0.0f, 0.0f, 0.55f, 0.55f, 0.55f, 0.7f, 0.7f, 0.7f, 0.25f); teapot(17.5f, 3.0f);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w * 16 <= h * 20)
        glOrtho(0.0, 20.0, 0.0, 20.0 * h / w, -10.0, 10.0);
    else
        glOrtho(0.0, 16.0 * w / h, 0.0, 16.0, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    GLfloat ambient[] = {0.0f, 0.0f, 0.0f, 1.0f};
    GLfloat diffuse[] = {1.0f, 1.0f, 1.0f, 1.0f};
    GLfloat position[] = {0.0f, 3.0f, 3.0f, 0.0f};
    GLfloat model_ambient[] = {0.2f, 0.2f, 0.2f, 1.0f};
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 320);
    glutCreateWindow("teapot_grid");
    glLightfv(GL_LIGHT0, GL_AMBIENT, ambient);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse);
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glFrontFace(GL_CW);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_AUTO_NORMAL);
    glEnable(GL_NORMALIZE);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.1f, 0.1f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
